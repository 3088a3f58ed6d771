<!-- A PulseGenerator whose width is over 100 % of its period. -->
<diagram name="m">
  <block type="PulseGenerator" name="pwm" width="120"/>
  <block type="Outport" name="y"/>
  <line from="pwm" to="y"/>
</diagram>
