<!-- A CompareToZero whose operator is not a relational one. -->
<diagram name="m">
  <block type="Constant" name="v" value="1.5"/>
  <block type="CompareToZero" name="c" operator="=&lt;"/>
  <block type="Outport" name="y"/>
  <line from="v" to="c"/>
  <line from="c" to="y"/>
</diagram>
