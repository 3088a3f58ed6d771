<?xml version="1.0" encoding="UTF-8"?>
<!-- A ToFile with an empty file name. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="ToFile" name="log" file=""/>
  <block type="Outport" name="y"/>
  <line from="c" to="log"/>
  <line from="c" to="y"/>
</diagram>
