<?xml version="1.0" encoding="UTF-8"?>
<!-- A BusSelector that feeds the bus it selects from. -->
<diagram name="m">
  <block type="Constant" name="c" value="1"/>
  <block type="BusCreator" name="bus"/>
  <block type="BusSelector" name="s" signals="signal1 signal2"/>
  <block type="Outport" name="y" port="1"/>
  <line from="s:1" to="bus:1"/>
  <line from="c" to="bus:2"/>
  <line from="bus" to="s"/>
  <line from="s:1" to="y"/>
</diagram>
