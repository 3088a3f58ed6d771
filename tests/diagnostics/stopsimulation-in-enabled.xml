<?xml version="1.0" encoding="UTF-8"?>
<!-- A StopSimulation inside an enabled subsystem. -->
<diagram name="m">
  <block type="Constant" name="c" value="1"/>
  <block type="Clock" name="t"/>
  <subsystem name="sub">
    <block type="Inport" name="u" port="1"/>
    <block type="EnablePort" name="en"/>
    <block type="StopSimulation" name="stop"/>
    <line from="u" to="stop"/>
  </subsystem>
  <block type="Outport" name="y"/>
  <line from="t" to="sub:1"/>
  <line from="c" to="sub:2"/>
  <line from="t" to="y"/>
</diagram>
