<!-- AirData with its DCM and density swapped: two errors, one per input. -->
<diagram name="m">
  <block type="Constant" name="v" value="[100 0 5]"/>
  <block type="Constant" name="c" value="[1 0 0 0 1 0 0 0 1]"/>
  <block type="Constant" name="w" value="[0 0 0]"/>
  <block type="Constant" name="rho" value="1.2"/>
  <block type="Constant" name="a" value="340"/>
  <block type="AirData" name="air"/>
  <block type="Outport" name="y"/>
  <line from="v" to="air:1"/>
  <line from="rho" to="air:2"/>
  <line from="w" to="air:3"/>
  <line from="c" to="air:4"/>
  <line from="a" to="air:5"/>
  <line from="air:2" to="y"/>
</diagram>
