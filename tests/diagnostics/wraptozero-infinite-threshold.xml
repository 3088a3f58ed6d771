<!-- A WrapToZero whose threshold is not finite. -->
<diagram name="m">
  <block type="Constant" name="v" value="1"/>
  <block type="WrapToZero" name="w" threshold="inf"/>
  <block type="Outport" name="y"/>
  <line from="v" to="w"/>
  <line from="w" to="y"/>
</diagram>
