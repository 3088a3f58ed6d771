<?xml version="1.0" encoding="UTF-8"?>
<!--
  TransportDelay in an enabled subsystem that resets its states when
  enabled again (its buffer then starts empty: ic until a delay has
  passed), for the other backends' bit-identity tests only: no golden
  trace.  The init writes the delay's held output, ic.  c, the delay's
  tunable ic, is the batch test's sweep.
-->
<diagram name="delay_enabled">
  <solver method="rk4" step="1/64" stop="3"/>
  <param name="c" value="0.5"/>
  <block type="Sine" name="s"/>
  <block type="Sine" name="gate" frequency="4"/>
  <subsystem name="sub">
    <block type="Inport" name="u" port="1"/>
    <block type="EnablePort" name="en" states="reset"/>
    <block type="TransportDelay" name="d" delay="0.25" ic="c" buffer="32"/>
    <block type="Outport" name="y" port="1"/>
    <line from="u" to="d"/>
    <line from="d" to="y"/>
  </subsystem>
  <block type="Outport" name="y"/>
  <line from="s" to="sub:1"/>
  <line from="gate" to="sub:2"/>
  <line from="sub" to="y"/>
</diagram>
