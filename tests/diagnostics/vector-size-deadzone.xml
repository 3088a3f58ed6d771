<!-- A vector start of 3 elements for a signal of width 2. -->
<diagram name="m">
  <block type="Constant" name="v" value="[1 2]"/>
  <block type="DeadZone" name="dz" start="[-1 -1 -1]"/>
  <block type="Outport" name="y"/>
  <line from="v" to="dz"/>
  <line from="dz" to="y"/>
</diagram>
