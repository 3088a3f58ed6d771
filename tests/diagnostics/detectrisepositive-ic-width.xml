<!-- A DetectRisePositive whose initial condition has 2 elements for a scalar input. -->
<diagram name="m">
  <block type="Ramp" name="r"/>
  <block type="DetectRisePositive" name="s" ic="[0 1]"/>
  <block type="Outport" name="y"/>
  <line from="r" to="s"/>
  <line from="s" to="y"/>
</diagram>
