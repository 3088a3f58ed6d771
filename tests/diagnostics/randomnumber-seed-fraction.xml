<!-- A RandomNumber whose seed is not a whole number. -->
<diagram name="m">
  <block type="RandomNumber" name="s" seed="1.5" sample="0.1"/>
  <block type="Outport" name="y"/>
  <line from="s" to="y"/>
</diagram>
