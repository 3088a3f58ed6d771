<!-- At most one solver element. -->
<diagram name="m">
  <solver method="euler"/>
  <solver step="0.1"/>
  <block type="Clock" name="c"/>
  <block type="Outport" name="y"/>
  <line from="c" to="y"/>
</diagram>
