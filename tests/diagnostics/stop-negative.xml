<!-- The stop time must not be negative. -->
<diagram name="m">
  <solver step="0.01" stop="-1"/>
  <block type="Clock" name="c"/>
  <block type="Outport" name="y"/>
  <line from="c" to="y"/>
</diagram>
