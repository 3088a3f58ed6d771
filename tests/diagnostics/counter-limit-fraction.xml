<!-- A Counter whose limit is not a whole number. -->
<diagram name="m">
  <block type="Counter" name="s" limit="2.5" sample="0.1"/>
  <block type="Outport" name="y"/>
  <line from="s" to="y"/>
</diagram>
