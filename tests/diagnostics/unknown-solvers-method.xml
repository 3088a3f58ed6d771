<!-- The solvers attribute names a method that does not exist. -->
<diagram name="m">
  <solver method="rk4" step="0.01" stop="1" solvers="dp5 ode45"/>
  <block type="Clock" name="c"/>
  <block type="Outport" name="y"/>
  <line from="c" to="y"/>
</diagram>
