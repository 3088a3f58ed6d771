<!-- The ellipsoid's a is one number. -->
<diagram name="m">
  <block type="Constant" name="r" value="[6378137 0 0]"/>
  <block type="EcefToGeodetic" name="e2g" a="[6378137 6356752]"/>
  <block type="Outport" name="y"/>
  <line from="r" to="e2g"/>
  <line from="e2g" to="y"/>
</diagram>
