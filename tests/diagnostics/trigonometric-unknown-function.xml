<!-- Trigonometric function names are lower case, as in C. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Trigonometric" name="tr" function="Sin"/>
  <block type="Outport" name="y"/>
  <line from="c" to="tr"/>
  <line from="tr" to="y"/>
</diagram>
