<!-- An upper limit of 3 elements on a signal of width 2. -->
<diagram name="m">
  <block type="Constant" name="a" value="[1 2]"/>
  <block type="Saturation" name="sat" upper="[1 2 3]" lower="0"/>
  <block type="Outport" name="y"/>
  <line from="a" to="sat"/>
  <line from="sat" to="y"/>
</diagram>
