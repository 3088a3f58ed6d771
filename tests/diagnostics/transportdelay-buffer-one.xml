<!-- A TransportDelay whose buffer keeps one sample: it cannot interpolate. -->
<diagram name="m">
  <block type="Sine" name="r"/>
  <block type="TransportDelay" name="d" delay="0.5" buffer="1"/>
  <block type="Outport" name="y"/>
  <line from="r" to="d"/>
  <line from="d" to="y"/>
</diagram>
