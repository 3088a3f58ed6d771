<?xml version="1.0" encoding="UTF-8"?>
<!--
  routing.xml drawn with lines instead of Goto and From (same model name,
  same blocks otherwise): the generated C of the two must be the same
  but for the file names in its header comments (routing_same.sh).
-->
<diagram name="routing">
  <solver method="rk4" step="1/64" stop="4"/>
  <param name="k" value="0.75"/>
  <block type="Sine" name="s" frequency="2"/>
  <block type="Step" name="st" time="1" after="3"/>
  <block type="Ramp" name="r" slope="0.5"/>
  <block type="Gain" name="ka" k="k"/>
  <block type="Integrator" name="int_a"/>
  <subsystem name="sub">
    <block type="Inport" name="u" port="1"/>
    <block type="Inport" name="s" port="2"/>
    <subsystem name="inner">
      <block type="Inport" name="a" port="1"/>
      <block type="Inport" name="b" port="2"/>
      <block type="Sum" name="sum"/>
      <block type="Gain" name="twice" k="2"/>
      <block type="Outport" name="y" port="1"/>
      <line from="a" to="sum:1"/>
      <line from="b" to="sum:2"/>
      <line from="sum" to="twice"/>
      <line from="twice" to="y"/>
    </subsystem>
    <block type="Outport" name="y" port="1"/>
    <line from="s" to="inner:1"/>
    <line from="u" to="inner:2"/>
    <line from="inner" to="y"/>
  </subsystem>
  <block type="Outport" name="a" port="1"/>
  <block type="Outport" name="ia" port="2"/>
  <block type="Outport" name="l" port="3"/>
  <block type="Outport" name="y" port="4"/>
  <line from="s" to="ka"/>
  <line from="ka" to="a"/>
  <line from="ka" to="int_a"/>
  <line from="int_a" to="ia"/>
  <line from="r" to="l"/>
  <line from="st" to="sub:1"/>
  <line from="s" to="sub:2"/>
  <line from="sub" to="y"/>
</diagram>
