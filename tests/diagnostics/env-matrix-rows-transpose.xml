<!-- rows is an integer >= 1 and transpose is no or yes: both reported. -->
<diagram name="m">
  <block type="Constant" name="A" value="[1 2 3 4]"/>
  <block type="Constant" name="u" value="[1 2]"/>
  <block type="MatrixMultiply" name="mm" rows="0" transpose="true"/>
  <block type="Outport" name="y"/>
  <line from="A" to="mm:1"/>
  <line from="u" to="mm:2"/>
  <line from="mm" to="y"/>
</diagram>
