<?xml version="1.0" encoding="UTF-8"?>
<!-- A line into a From. -->
<diagram name="m">
  <block type="Constant" name="c" value="1"/>
  <block type="Goto" name="g" tag="A"/>
  <block type="From" name="f" tag="A"/>
  <block type="Terminator" name="t"/>
  <line from="c" to="g"/>
  <line from="c" to="f"/>
  <line from="f" to="t"/>
</diagram>
