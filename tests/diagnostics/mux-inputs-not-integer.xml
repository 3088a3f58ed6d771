<!-- Mux inputs is a count. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Mux" name="mx" inputs="2.5"/>
  <block type="Outport" name="y"/>
  <line from="c" to="mx:1"/>
  <line from="c" to="mx:2"/>
  <line from="mx" to="y"/>
</diagram>
