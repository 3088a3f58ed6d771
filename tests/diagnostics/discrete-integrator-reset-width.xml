<!-- A reset input as wide as neither 1 nor the integrated signal. -->
<diagram name="m">
  <block type="Constant" name="u" value="[1 2]"/>
  <block type="Constant" name="r" value="[0 0 1]"/>
  <block type="DiscreteIntegrator" name="i" reset="level" ic="[0 0]" sample="0.1"/>
  <block type="Outport" name="y"/>
  <line from="u" to="i:1"/>
  <line from="r" to="i:2"/>
  <line from="i" to="y"/>
</diagram>
