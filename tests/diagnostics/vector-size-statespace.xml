<!-- B has 3 rows but A is 2x2. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="StateSpace" name="ss" A="[0 1; -1 0]" B="[0; 1; 0]" C="[1 0]" D="0"/>
  <block type="Outport" name="y"/>
  <line from="c" to="ss"/>
  <line from="ss" to="y"/>
</diagram>
