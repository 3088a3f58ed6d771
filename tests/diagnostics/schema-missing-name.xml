<!-- A block without its required name attribute. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Outport"/>
  <line from="c" to="y"/>
</diagram>
