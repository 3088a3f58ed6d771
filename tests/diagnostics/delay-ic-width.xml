<?xml version="1.0" encoding="UTF-8"?>
<!-- A Delay's external initial condition as wide as neither 1 nor its signal -->
<diagram name="d">
  <block type="Constant" name="u" value="[1 2]"/>
  <block type="Constant" name="x0" value="[0 0 1]"/>
  <block type="Delay" name="dl" length="2" icsource="external" sample="0.1"/>
  <block type="Outport" name="y"/>
  <line from="u" to="dl:1"/>
  <line from="x0" to="dl:2"/>
  <line from="dl" to="y"/>
</diagram>
