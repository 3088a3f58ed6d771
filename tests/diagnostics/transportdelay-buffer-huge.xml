<!-- A TransportDelay whose buffer would take 2e6 doubles of memory. -->
<diagram name="m">
  <block type="Sine" name="r"/>
  <block type="TransportDelay" name="d" delay="0.5" buffer="1000000"/>
  <block type="Outport" name="y"/>
  <line from="r" to="d"/>
  <line from="d" to="y"/>
</diagram>
