<!-- A param may not take the name of a constant or a function. -->
<diagram name="m">
  <param name="pi" value="3"/>
  <param name="sin" value="1"/>
  <block type="Clock" name="c"/>
  <block type="Outport" name="y"/>
  <line from="c" to="y"/>
</diagram>
