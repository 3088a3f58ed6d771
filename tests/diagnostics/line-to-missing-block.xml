<!-- A line to a block that does not exist. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Outport" name="y"/>
  <line from="c" to="y"/>
  <line from="c" to="scope"/>
</diagram>
