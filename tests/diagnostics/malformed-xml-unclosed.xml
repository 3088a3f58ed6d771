<!-- A file cut off after a complete element: the root is never closed. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Outport" name="y"/>
  <line from="c" to="y"/>
