<!-- A Math function that is not one of the block's: sqrt is its own block. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Math" name="m" function="sqrt"/>
  <block type="Outport" name="y"/>
  <line from="c" to="m"/>
  <line from="m" to="y"/>
</diagram>
