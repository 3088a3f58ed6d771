<?xml version="1.0" encoding="UTF-8"?>
<!-- SixDofEcef: inertia inputs of width 5 -->
<diagram name="d">
  <block type="Constant" name="F" value="[0 0 0]"/>
  <block type="Constant" name="M" value="[0 0 0]"/>
  <block type="Constant" name="m" value="1"/>
  <block type="Constant" name="I" value="[1 2 3 4 5]"/>
  <block type="SixDofEcef" name="eom"/>
  <line from="F" to="eom:1"/>
  <line from="M" to="eom:2"/>
  <line from="m" to="eom:3"/>
  <line from="m" to="eom:4"/>
  <line from="I" to="eom:5"/>
  <line from="I" to="eom:6"/>
  <block type="Outport" name="y"/>
  <line from="eom:5" to="y"/>
</diagram>
