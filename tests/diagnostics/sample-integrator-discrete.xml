<!-- An Integrator (continuous states) given a discrete sample time. -->
<diagram name="m">
  <block type="Sine" name="s"/>
  <block type="Integrator" name="i" sample="0.1"/>
  <block type="Outport" name="y"/>
  <line from="s" to="i"/>
  <line from="i" to="y"/>
</diagram>
