<!-- A VariableTransportDelay of a 2-vector with a 3-wide delay input. -->
<diagram name="m">
  <block type="Constant" name="r" value="[1 2]"/>
  <block type="Constant" name="dl" value="[0.1 0.2 0.3]"/>
  <block type="VariableTransportDelay" name="d"/>
  <block type="Outport" name="y"/>
  <line from="r" to="d:1"/>
  <line from="dl" to="d:2"/>
  <line from="d" to="y"/>
</diagram>
