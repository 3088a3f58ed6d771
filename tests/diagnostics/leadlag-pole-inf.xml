<!-- A LeadLag whose pole is not finite. -->
<diagram name="m">
  <solver method="rk4" step="0.01" stop="1"/>
  <block type="Sine" name="r"/>
  <block type="LeadLag" name="c" sample="0.05" pole="inf"/>
  <block type="Outport" name="y"/>
  <line from="r" to="c"/>
  <line from="c" to="y"/>
</diagram>
