<!-- A Mux of nothing. -->
<diagram name="m">
  <block type="Mux" name="x" inputs="0"/>
  <block type="Outport" name="y"/>
  <line from="x" to="y"/>
</diagram>
