<?xml version="1.0" encoding="UTF-8"?>
<!-- Ports by name: only a subsystem's (or a DaveML block's), and only names of its Inports and Outports. -->
<diagram name="np">
  <solver method="rk4" step="0.1" stop="1"/>
  <block type="Constant" name="a" value="2"/>
  <block type="Constant" name="b" value="3"/>
  <subsystem name="s">
    <block type="Inport" name="x"/>
    <block type="Inport" name="y"/>
    <block type="Gain" name="g" k="10"/>
    <block type="Sum" name="d" signs="+-"/>
    <block type="Outport" name="sum"/>
    <block type="Outport" name="diff"/>
    <line from="x" to="g"/>
    <line from="g" to="d:1"/>
    <line from="y" to="d:2"/>
    <line from="g" to="sum"/>
    <line from="d" to="diff"/>
  </subsystem>
  <block type="Outport" name="o1"/>
  <block type="Outport" name="o2"/>
  <line from="a" to="s:y"/>
  <line from="b" to="a:x"/>
  <line from="s:nope" to="o1"/>
  <line from="s:sum" to="o2"/>
</diagram>
