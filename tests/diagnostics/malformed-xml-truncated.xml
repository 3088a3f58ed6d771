<!-- A file cut off in the middle of an element. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Outport" na