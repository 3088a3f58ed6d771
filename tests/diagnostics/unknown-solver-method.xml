<!-- A solver method that is not one of the five. -->
<diagram name="m">
  <solver method="rk45" step="0.01" stop="1"/>
  <block type="Clock" name="c"/>
  <block type="Outport" name="y"/>
  <line from="c" to="y"/>
</diagram>
