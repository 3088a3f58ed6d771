<?xml version="1.0" encoding="UTF-8"?>
<!-- An action subsystem whose action port is driven by a sine, not an If or SwitchCase. -->
<diagram name="m">
  <block type="Sine" name="s"/>
  <subsystem name="sub">
    <block type="ActionPort" name="act"/>
    <block type="Constant" name="c" value="1"/>
    <block type="Outport" name="y" port="1"/>
    <line from="c" to="y"/>
  </subsystem>
  <block type="Outport" name="y"/>
  <line from="s" to="sub:1"/>
  <line from="sub" to="y"/>
</diagram>
