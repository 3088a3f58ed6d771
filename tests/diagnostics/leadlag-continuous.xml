<!-- A LeadLag without a discrete rate: its input is continuous. -->
<diagram name="m">
  <solver method="rk4" step="0.01" stop="1"/>
  <block type="Sine" name="r"/>
  <block type="LeadLag" name="c"/>
  <block type="Outport" name="y"/>
  <line from="r" to="c"/>
  <line from="c" to="y"/>
</diagram>
