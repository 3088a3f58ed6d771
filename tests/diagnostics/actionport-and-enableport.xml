<?xml version="1.0" encoding="UTF-8"?>
<!-- A subsystem with both an ActionPort and an EnablePort. -->
<diagram name="m">
  <block type="Sine" name="s"/>
  <block type="If" name="sel" if="u1 > 0"/>
  <subsystem name="sub">
    <block type="ActionPort" name="act"/>
    <block type="EnablePort" name="en"/>
    <block type="Constant" name="c" value="1"/>
    <block type="Outport" name="y" port="1"/>
    <line from="c" to="y"/>
  </subsystem>
  <block type="Outport" name="y"/>
  <line from="s" to="sel"/>
  <line from="sel" to="sub:1"/>
  <line from="s" to="sub:2"/>
  <line from="sub" to="y"/>
</diagram>
