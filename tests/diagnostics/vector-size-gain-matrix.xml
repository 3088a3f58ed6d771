<!-- A 2x3 matrix gain needs an input of width 3, not 2. -->
<diagram name="m">
  <block type="Constant" name="a" value="[1 2]"/>
  <block type="Gain" name="g" k="[1 0 0; 0 1 0]"/>
  <block type="Outport" name="y"/>
  <line from="a" to="g"/>
  <line from="g" to="y"/>
</diagram>
