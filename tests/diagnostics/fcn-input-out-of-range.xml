<!-- u[3] of an input of width 2. -->
<diagram name="m">
  <block type="Constant" name="v" value="[1 2]"/>
  <block type="Fcn" name="f" expr="u[1] + u[3]"/>
  <block type="Outport" name="y"/>
  <line from="v" to="f"/>
  <line from="f" to="y"/>
</diagram>
