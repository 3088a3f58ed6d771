<!-- A Rounding whose function is none of floor, ceil, round, fix. -->
<diagram name="m">
  <block type="Constant" name="v" value="1.5"/>
  <block type="Rounding" name="r" function="nearest"/>
  <block type="Outport" name="y"/>
  <line from="v" to="r"/>
  <line from="r" to="y"/>
</diagram>
