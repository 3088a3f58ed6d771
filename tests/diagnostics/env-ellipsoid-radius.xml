<!-- An ellipsoid's semi-major axis a must be > 0. -->
<diagram name="m">
  <block type="Constant" name="lla" value="[0 0 0]"/>
  <block type="GeodeticToEcef" name="g2e" a="-6378137"/>
  <block type="Outport" name="y"/>
  <line from="lla" to="g2e"/>
  <line from="g2e" to="y"/>
</diagram>
