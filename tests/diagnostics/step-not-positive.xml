<!-- The step size must be > 0. -->
<diagram name="m">
  <solver step="0" stop="1"/>
  <block type="Clock" name="c"/>
  <block type="Outport" name="y"/>
  <line from="c" to="y"/>
</diagram>
