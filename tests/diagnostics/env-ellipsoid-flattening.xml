<!-- A flattening of 1 is no ellipsoid (b = 0): 0 <= f < 1. -->
<diagram name="m">
  <block type="Constant" name="r" value="[6378137 0 0]"/>
  <block type="EcefToGeodetic" name="e2g" f="1"/>
  <block type="Outport" name="y"/>
  <line from="r" to="e2g"/>
  <line from="e2g" to="y"/>
</diagram>
