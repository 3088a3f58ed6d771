<?xml version="1.0" encoding="UTF-8"?>
<!-- A Merge of a scalar and a 2-wide action subsystem output. -->
<diagram name="m">
  <block type="Sine" name="s"/>
  <block type="SwitchCase" name="sw" cases="{1, 2}" default="no"/>
  <subsystem name="one">
    <block type="ActionPort" name="act"/>
    <block type="Constant" name="c" value="1"/>
    <block type="Outport" name="y" port="1"/>
    <line from="c" to="y"/>
  </subsystem>
  <subsystem name="two">
    <block type="ActionPort" name="act"/>
    <block type="Constant" name="c" value="[1 2]"/>
    <block type="Outport" name="y" port="1"/>
    <line from="c" to="y"/>
  </subsystem>
  <block type="Merge" name="m"/>
  <block type="Outport" name="y"/>
  <line from="s" to="sw"/>
  <line from="sw:1" to="one:1"/>
  <line from="sw:2" to="two:1"/>
  <line from="one" to="m:1"/>
  <line from="two" to="m:2"/>
  <line from="m" to="y"/>
</diagram>
