<!-- The step size must be > 0: an expression, evaluated. -->
<diagram name="m">
  <param name="h" value="0.01"/>
  <solver step="-h" stop="1"/>
  <block type="Clock" name="c"/>
  <block type="Outport" name="y"/>
  <line from="c" to="y"/>
</diagram>
