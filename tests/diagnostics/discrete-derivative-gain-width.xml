<!-- A DiscreteDerivative whose gain vector does not fit its input. -->
<diagram name="m">
  <block type="Sine" name="s"/>
  <block type="DiscreteDerivative" name="f" gain="[1 2]" sample="0.1"/>
  <block type="Outport" name="y"/>
  <line from="s" to="f"/>
  <line from="f" to="y"/>
</diagram>
