<!-- An Integrator's reset input as wide as neither 1 nor its state. -->
<diagram name="m">
  <block type="Constant" name="u" value="[1 2]"/>
  <block type="Constant" name="r" value="[0 0 1]"/>
  <block type="Integrator" name="i" ic="[0 0]" reset="level"/>
  <block type="Outport" name="y"/>
  <line from="u" to="i:1"/>
  <line from="r" to="i:2"/>
  <line from="i" to="y"/>
</diagram>
