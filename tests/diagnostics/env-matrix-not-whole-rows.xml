<!-- MatrixMultiply's A must hold rows times a whole number of columns. -->
<diagram name="m">
  <block type="Constant" name="A" value="[1 2 3 4 5 6 7 8]"/>
  <block type="Constant" name="u" value="[1 2 3]"/>
  <block type="MatrixMultiply" name="mm"/>
  <block type="Outport" name="y"/>
  <line from="A" to="mm:1"/>
  <line from="u" to="mm:2"/>
  <line from="mm" to="y"/>
</diagram>
