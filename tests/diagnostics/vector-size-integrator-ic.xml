<!-- An initial condition of 3 elements on an input of width 2. -->
<diagram name="m">
  <block type="Constant" name="a" value="[1 2]"/>
  <block type="Integrator" name="x" ic="[0 0 0]"/>
  <block type="Outport" name="y"/>
  <line from="a" to="x"/>
  <line from="x" to="y"/>
</diagram>
