<!-- B has 1 column (one input) but the input has width 2. -->
<diagram name="m">
  <block type="Constant" name="a" value="[1 2]"/>
  <block type="StateSpace" name="ss" A="[0 1; -1 0]" B="[0; 1]" C="[1 0]" D="0"/>
  <block type="Outport" name="y"/>
  <line from="a" to="ss"/>
  <line from="ss" to="y"/>
</diagram>
