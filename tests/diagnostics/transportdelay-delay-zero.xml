<!-- A TransportDelay whose delay is 0. -->
<diagram name="m">
  <block type="Sine" name="r"/>
  <block type="TransportDelay" name="d" delay="0"/>
  <block type="Outport" name="y"/>
  <line from="r" to="d"/>
  <line from="d" to="y"/>
</diagram>
