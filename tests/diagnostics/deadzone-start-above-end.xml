<!-- A DeadZone whose start is above its end (element 2 of the vectors). -->
<diagram name="m">
  <block type="Constant" name="v" value="[1 2]"/>
  <block type="DeadZone" name="dz" start="[-1 1]" end="[1 0]"/>
  <block type="Outport" name="y"/>
  <line from="v" to="dz"/>
  <line from="dz" to="y"/>
</diagram>
