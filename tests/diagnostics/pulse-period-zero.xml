<!-- A PulseGenerator whose period is 0. -->
<diagram name="m">
  <block type="PulseGenerator" name="pwm" period="0"/>
  <block type="Outport" name="y"/>
  <line from="pwm" to="y"/>
</diagram>
