<?xml version="1.0" encoding="UTF-8"?>
<!-- A Reshape whose dims do not hold its input's elements, and an
     IndexVector whose index input is a vector. -->
<diagram name="m">
  <block type="Constant" name="u" value="[1 2 3]"/>
  <block type="Reshape" name="r" dims="[2 2]"/>
  <block type="IndexVector" name="iv"/>
  <block type="Outport" name="y" port="1"/>
  <block type="Outport" name="yi" port="2"/>
  <line from="u" to="r"/>
  <line from="r" to="y"/>
  <line from="u" to="iv:1"/>
  <line from="u" to="iv:2"/>
  <line from="iv" to="yi"/>
</diagram>
