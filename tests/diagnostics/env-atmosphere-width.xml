<!-- An Atmosphere takes one height, not a vector of them. -->
<diagram name="m">
  <block type="Constant" name="h" value="[0 1000]"/>
  <block type="Atmosphere" name="atm"/>
  <block type="Outport" name="y"/>
  <line from="h" to="atm"/>
  <line from="atm:1" to="y"/>
</diagram>
