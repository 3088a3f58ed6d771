<!-- MinMax computes min or max, nothing else. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="MinMax" name="mm" function="mean"/>
  <block type="Outport" name="y"/>
  <line from="c" to="mm"/>
  <line from="mm" to="y"/>
</diagram>
