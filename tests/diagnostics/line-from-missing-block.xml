<!-- A line from a block that does not exist. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Outport" name="y"/>
  <line from="clk" to="y"/>
</diagram>
