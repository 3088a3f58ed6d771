<?xml version="1.0" encoding="UTF-8"?>
<!-- Function-call subsystems: a FunctionCallGenerator calls "task"
     every 0.05 s from 0.02 s, and "fast" every 0.025 s, which the 0.01 s
     grid meets only now and then (the first major time from each
     n*0.025).  Each called subsystem counts its calls (a Sum and a
     UnitDelay: the delay is one call) and samples a sine, holding both
     between calls.  fcall_ref.py computes them from the call times. -->
<diagram name="fcall">
  <solver method="rk4" step="0.01" stop="1"/>
  <param name="g" value="1"/>
  <block type="Sine" name="u" amplitude="g" frequency="5"/>
  <block type="Constant" name="one" value="1"/>
  <block type="FunctionCallGenerator" name="every50ms" period="0.05"
         offset="0.02"/>
  <block type="FunctionCallGenerator" name="every25ms" period="0.025"/>
  <subsystem name="task">
    <block type="Inport" name="u" port="1"/>
    <block type="Inport" name="one" port="2"/>
    <block type="TriggerPort" name="call" edge="function-call"/>
    <block type="Sum" name="s" signs="++"/>
    <block type="UnitDelay" name="d"/>
    <block type="Gain" name="k" k="2"/>
    <block type="Outport" name="calls" port="1"/>
    <block type="Outport" name="sampled" port="2"/>
    <line from="one" to="s:1"/>
    <line from="d" to="s:2"/>
    <line from="s" to="d"/>
    <line from="s" to="calls"/>
    <line from="u" to="k"/>
    <line from="k" to="sampled"/>
  </subsystem>
  <subsystem name="fast">
    <block type="Inport" name="u" port="1"/>
    <block type="Inport" name="one" port="2"/>
    <block type="TriggerPort" name="call" edge="function-call"/>
    <block type="Sum" name="s" signs="++"/>
    <block type="UnitDelay" name="d"/>
    <block type="Gain" name="k" k="1"/>
    <block type="Outport" name="calls" port="1"/>
    <block type="Outport" name="sampled" port="2"/>
    <line from="one" to="s:1"/>
    <line from="d" to="s:2"/>
    <line from="s" to="d"/>
    <line from="s" to="calls"/>
    <line from="u" to="k"/>
    <line from="k" to="sampled"/>
  </subsystem>
  <block type="Outport" name="task_calls"/>
  <block type="Outport" name="task_sampled"/>
  <block type="Outport" name="fast_calls"/>
  <block type="Outport" name="fast_sampled"/>
  <block type="Outport" name="call"/>
  <line from="u" to="task:1"/>
  <line from="one" to="task:2"/>
  <line from="every50ms" to="task:3"/>
  <line from="u" to="fast:1"/>
  <line from="one" to="fast:2"/>
  <line from="every25ms" to="fast:3"/>
  <line from="task:1" to="task_calls"/>
  <line from="task:2" to="task_sampled"/>
  <line from="fast:1" to="fast_calls"/>
  <line from="fast:2" to="fast_sampled"/>
  <line from="every50ms" to="call"/>
</diagram>
