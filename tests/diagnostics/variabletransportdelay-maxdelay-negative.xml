<!-- A VariableTransportDelay whose largest delay is negative. -->
<diagram name="m">
  <block type="Sine" name="r"/>
  <block type="Constant" name="dl" value="0.1"/>
  <block type="VariableTransportDelay" name="d" maxdelay="-1"/>
  <block type="Outport" name="y"/>
  <line from="r" to="d:1"/>
  <line from="dl" to="d:2"/>
  <line from="d" to="y"/>
</diagram>
