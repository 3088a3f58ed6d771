<!-- A RandomNumber with a negative variance. -->
<diagram name="m">
  <block type="RandomNumber" name="s" variance="-1" sample="0.1"/>
  <block type="Outport" name="y"/>
  <line from="s" to="y"/>
</diagram>
