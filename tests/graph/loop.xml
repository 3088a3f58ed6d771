<?xml version="1.0" encoding="UTF-8"?>
<!--
  blockc graph: an algebraic loop, s -> fb/k -> s through a subsystem's
  ports; the graph is written with the loop in red, and blockc graph
  reports the loop and exits with status 1.  The Integrator after it is
  not on the loop.
-->
<diagram name="graph_loop">
  <block type="Clock" name="t"/>
  <block type="Sum" name="s" signs="+-"/>
  <subsystem name="fb">
    <block type="Inport" name="in"/>
    <block type="Gain" name="k" k="0.5"/>
    <block type="Outport" name="out"/>
    <line from="in" to="k"/>
    <line from="k" to="out"/>
  </subsystem>
  <block type="Integrator" name="i"/>
  <block type="Outport" name="y"/>
  <line from="t" to="s:1"/>
  <line from="fb" to="s:2"/>
  <line from="s" to="fb"/>
  <line from="s" to="i"/>
  <line from="i" to="y"/>
</diagram>
