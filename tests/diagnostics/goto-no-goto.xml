<?xml version="1.0" encoding="UTF-8"?>
<!-- A From whose tag has a Goto that it cannot see: local to a subsystem. -->
<diagram name="m">
  <subsystem name="sub">
    <block type="Constant" name="c" value="1"/>
    <block type="Goto" name="g" tag="A"/>
    <line from="c" to="g"/>
  </subsystem>
  <block type="From" name="f" tag="A"/>
  <block type="Outport" name="y" port="1"/>
  <line from="f" to="y"/>
</diagram>
