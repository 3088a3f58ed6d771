<?xml version="1.0" encoding="UTF-8"?>
<!-- A Merge whose second input is a sine, not an action subsystem's output. -->
<diagram name="m">
  <block type="Sine" name="s"/>
  <block type="If" name="sel" if="u1 > 0" else="no"/>
  <subsystem name="pos">
    <block type="ActionPort" name="act"/>
    <block type="Constant" name="c" value="1"/>
    <block type="Outport" name="y" port="1"/>
    <line from="c" to="y"/>
  </subsystem>
  <block type="Merge" name="m"/>
  <block type="Outport" name="y"/>
  <line from="s" to="sel"/>
  <line from="sel" to="pos:1"/>
  <line from="pos" to="m:1"/>
  <line from="s" to="m:2"/>
  <line from="m" to="y"/>
</diagram>
