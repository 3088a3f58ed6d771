<!-- A Saturation's lower limit above its upper limit. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Saturation" name="sat" lower="1" upper="0"/>
  <block type="Outport" name="y"/>
  <line from="c" to="sat"/>
  <line from="sat" to="y"/>
</diagram>
