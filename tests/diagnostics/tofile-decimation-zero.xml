<?xml version="1.0" encoding="UTF-8"?>
<!-- A ToFile whose decimation is not a whole number >= 1. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="ToFile" name="log" file="log.csv" decimation="0"/>
  <block type="Outport" name="y"/>
  <line from="c" to="log"/>
  <line from="c" to="y"/>
</diagram>
