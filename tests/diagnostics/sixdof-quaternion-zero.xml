<?xml version="1.0" encoding="UTF-8"?>
<!-- SixDofBody: a zero quaternion -->
<diagram name="d">
  <block type="Constant" name="F" value="[0 0 0]"/>
  <block type="Constant" name="M" value="[0 0 0]"/>
  <block type="SixDofBody" name="eom" mass="1" inertia="[1 2 3]" quaternion="[0 0 0 0]"/>
  <line from="F" to="eom:1"/>
  <line from="M" to="eom:2"/>
  <block type="Outport" name="y"/>
  <line from="eom:1" to="y"/>
</diagram>
