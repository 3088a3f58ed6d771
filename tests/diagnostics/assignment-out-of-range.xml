<?xml version="1.0" encoding="UTF-8"?>
<!-- Assignment into a 3-wide u1: index 4 is out of range; and a u2 of
     width 2 for 3 indices. -->
<diagram name="m">
  <block type="Constant" name="u1" value="[1 2 3]"/>
  <block type="Constant" name="u2" value="[7 8]"/>
  <block type="Assignment" name="a" indices="[4 1]"/>
  <block type="Assignment" name="b" indices="[1 2 3]"/>
  <block type="Outport" name="ya" port="1"/>
  <block type="Outport" name="yb" port="2"/>
  <line from="u1" to="a:1"/>
  <line from="u2" to="a:2"/>
  <line from="u1" to="b:1"/>
  <line from="u2" to="b:2"/>
  <line from="a" to="ya"/>
  <line from="b" to="yb"/>
</diagram>
