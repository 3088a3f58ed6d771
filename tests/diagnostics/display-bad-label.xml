<?xml version="1.0" encoding="UTF-8"?>
<!-- A Display whose label has a quote in it. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Display" name="show" label="a&quot;b"/>
  <block type="Outport" name="y"/>
  <line from="c" to="show"/>
  <line from="c" to="y"/>
</diagram>
