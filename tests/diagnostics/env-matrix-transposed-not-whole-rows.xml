<!-- The same with transpose: the output width depends on it, so the
     error comes while widths are settled. -->
<diagram name="m">
  <block type="Constant" name="A" value="[1 2 3 4 5]"/>
  <block type="Constant" name="u" value="[1 2]"/>
  <block type="MatrixMultiply" name="mm" rows="2" transpose="yes"/>
  <block type="Outport" name="y"/>
  <line from="A" to="mm:1"/>
  <line from="u" to="mm:2"/>
  <line from="mm" to="y"/>
</diagram>
