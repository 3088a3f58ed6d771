<?xml version="1.0" encoding="UTF-8"?>
<!-- Two local Gotos of one tag in one system. -->
<diagram name="m">
  <block type="Constant" name="c" value="1"/>
  <block type="Goto" name="g1" tag="A"/>
  <block type="Goto" name="g2" tag="A"/>
  <block type="From" name="f" tag="A"/>
  <block type="Outport" name="y" port="1"/>
  <line from="c" to="g1"/>
  <line from="c" to="g2"/>
  <line from="f" to="y"/>
</diagram>
