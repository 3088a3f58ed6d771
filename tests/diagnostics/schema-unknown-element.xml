<!-- An element the format does not have. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <wire from="c" to="y"/>
  <block type="Outport" name="y"/>
  <line from="c" to="y"/>
</diagram>
