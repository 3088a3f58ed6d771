<?xml version="1.0" encoding="UTF-8"?>
<!-- A tag that is not a word. -->
<diagram name="m">
  <block type="From" name="f" tag="a b"/>
  <block type="Terminator" name="t"/>
  <line from="f" to="t"/>
</diagram>
