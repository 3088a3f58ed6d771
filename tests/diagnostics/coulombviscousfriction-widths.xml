<!-- A CoulombViscousFriction whose offset and gain have different lengths. -->
<diagram name="m">
  <block type="Ramp" name="r"/>
  <block type="CoulombViscousFriction" name="s" offset="[1 2]" gain="[1 2 3]"/>
  <block type="Outport" name="y"/>
  <line from="r" to="s"/>
  <line from="s" to="y"/>
</diagram>
