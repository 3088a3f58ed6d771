<?xml version="1.0" encoding="UTF-8"?>
<!-- A From that feeds the Goto of its own tag: a loop of wires. -->
<diagram name="m">
  <block type="Goto" name="g" tag="T"/>
  <block type="From" name="f" tag="T"/>
  <block type="Outport" name="y" port="1"/>
  <line from="f" to="g"/>
  <line from="f" to="y"/>
</diagram>
