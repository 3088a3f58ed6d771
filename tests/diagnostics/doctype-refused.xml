<?xml version="1.0"?>
<!-- A DOCTYPE could declare entities: refused outright. -->
<!DOCTYPE diagram [
  <!ENTITY k "2">
]>
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Gain" name="g" k="&k;"/>
  <block type="Outport" name="y"/>
  <line from="c" to="g"/>
  <line from="g" to="y"/>
</diagram>
