<!-- Gravity's model is j2 or spherical. -->
<diagram name="m">
  <block type="Constant" name="r" value="[6378137 0 0]"/>
  <block type="Gravity" name="g" model="point"/>
  <block type="Outport" name="y"/>
  <line from="r" to="g"/>
  <line from="g" to="y"/>
</diagram>
