<?xml version="1.0" encoding="UTF-8"?>
<!-- A Merge whose ic has 3 elements for inputs of width 2. -->
<diagram name="m">
  <block type="Sine" name="s"/>
  <block type="If" name="sel" if="u1 > 0"/>
  <subsystem name="pos">
    <block type="ActionPort" name="act"/>
    <block type="Constant" name="c" value="[1 2]"/>
    <block type="Outport" name="y" port="1"/>
    <line from="c" to="y"/>
  </subsystem>
  <subsystem name="neg">
    <block type="ActionPort" name="act"/>
    <block type="Constant" name="c" value="[3 4]"/>
    <block type="Outport" name="y" port="1"/>
    <line from="c" to="y"/>
  </subsystem>
  <block type="Merge" name="m" ic="[0 0 0]"/>
  <block type="Outport" name="y"/>
  <line from="s" to="sel"/>
  <line from="sel:1" to="pos:1"/>
  <line from="sel:2" to="neg:1"/>
  <line from="pos" to="m:1"/>
  <line from="neg" to="m:2"/>
  <line from="m" to="y"/>
</diagram>
