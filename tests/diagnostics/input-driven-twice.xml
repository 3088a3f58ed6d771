<!-- Two lines into the same input port. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Constant" name="k" value="1"/>
  <block type="Outport" name="y"/>
  <line from="c" to="y"/>
  <line from="k" to="y"/>
</diagram>
