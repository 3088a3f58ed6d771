<!-- An integration method DiscreteIntegrator does not know. -->
<diagram name="m">
  <block type="Sine" name="s"/>
  <block type="DiscreteIntegrator" name="i" method="euler" sample="0.1"/>
  <block type="Outport" name="y"/>
  <line from="s" to="i"/>
  <line from="i" to="y"/>
</diagram>
