<!-- A vector gain of 3 elements on an input of width 2. -->
<diagram name="m">
  <block type="Constant" name="a" value="[1 2]"/>
  <block type="Gain" name="g" k="[1 2 3]"/>
  <block type="Outport" name="y"/>
  <line from="a" to="g"/>
  <line from="g" to="y"/>
</diagram>
