<!-- A DiscreteStateSpace whose B does not match A. -->
<diagram name="m">
  <block type="Sine" name="s"/>
  <block type="DiscreteStateSpace" name="f" A="[0.9 0; 0 0.8]" B="[1]" C="[1 0]" D="0" sample="0.1"/>
  <block type="Outport" name="y"/>
  <line from="s" to="f"/>
  <line from="f" to="y"/>
</diagram>
