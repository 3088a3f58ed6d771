<!-- A is 2 x 3, so u must have 3 elements (and with transpose, 2). -->
<diagram name="m">
  <block type="Constant" name="A" value="[1 2 3 4 5 6]"/>
  <block type="Constant" name="u" value="[1 2]"/>
  <block type="Constant" name="v" value="[1 2 3]"/>
  <block type="MatrixMultiply" name="mm" rows="2"/>
  <block type="MatrixMultiply" name="mmt" rows="2" transpose="yes"/>
  <block type="Outport" name="y"/>
  <block type="Outport" name="yt"/>
  <line from="A" to="mm:1"/>
  <line from="u" to="mm:2"/>
  <line from="A" to="mmt:1"/>
  <line from="v" to="mmt:2"/>
  <line from="mm" to="y"/>
  <line from="mmt" to="yt"/>
</diagram>
