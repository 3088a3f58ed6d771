<?xml version="1.0" encoding="UTF-8"?>
<!-- A From that sees a local and a global Goto of its tag. -->
<diagram name="m">
  <block type="Constant" name="c" value="1"/>
  <block type="Goto" name="g1" tag="A"/>
  <subsystem name="sub">
    <block type="Inport" name="u" port="1"/>
    <block type="Goto" name="g2" tag="A" visibility="global"/>
    <line from="u" to="g2"/>
  </subsystem>
  <block type="From" name="f" tag="A"/>
  <block type="Outport" name="y" port="1"/>
  <line from="c" to="g1"/>
  <line from="c" to="sub"/>
  <line from="f" to="y"/>
</diagram>
