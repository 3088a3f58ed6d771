<!-- An Fcn expression that does not parse: the column and a caret. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Fcn" name="f" expr="2*u[1] + * 3"/>
  <block type="Outport" name="y"/>
  <line from="c" to="f"/>
  <line from="f" to="y"/>
</diagram>
