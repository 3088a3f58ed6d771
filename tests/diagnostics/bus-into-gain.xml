<?xml version="1.0" encoding="UTF-8"?>
<!-- A bus into a block that takes no bus, through a subsystem's ports;
     and a root Outport. -->
<diagram name="m">
  <block type="Constant" name="c" value="1"/>
  <block type="BusCreator" name="bus"/>
  <subsystem name="sub">
    <block type="Inport" name="u" port="1"/>
    <block type="Gain" name="g" k="2"/>
    <block type="Outport" name="y" port="1"/>
    <line from="u" to="g"/>
    <line from="g" to="y"/>
  </subsystem>
  <block type="Outport" name="y" port="1"/>
  <block type="Outport" name="b" port="2"/>
  <line from="c" to="bus:1"/>
  <line from="c" to="bus:2"/>
  <line from="bus" to="sub"/>
  <line from="sub" to="y"/>
  <line from="bus" to="b"/>
</diagram>
