<!-- An Integrator's lower limit above its upper limit. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Integrator" name="x" lower="1" upper="0"/>
  <block type="Outport" name="y"/>
  <line from="c" to="x"/>
  <line from="x" to="y"/>
</diagram>
