<!-- "Not equal" is ~= in a RelationalOperator, as in MATLAB. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Constant" name="k" value="1"/>
  <block type="RelationalOperator" name="rel" operator="!="/>
  <block type="Outport" name="y"/>
  <line from="c" to="rel:1"/>
  <line from="k" to="rel:2"/>
  <line from="rel" to="y"/>
</diagram>
