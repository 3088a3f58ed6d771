<!-- A RandomNumber whose seed is 2^32, one past the largest. -->
<diagram name="m">
  <block type="RandomNumber" name="s" seed="2^32" sample="0.1"/>
  <block type="Outport" name="y"/>
  <line from="s" to="y"/>
</diagram>
