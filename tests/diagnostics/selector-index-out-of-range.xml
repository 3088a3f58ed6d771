<!-- Index 4 of an input of width 3 (indices count from 1). -->
<diagram name="m">
  <block type="Constant" name="v" value="[1 2 3]"/>
  <block type="Selector" name="sel" indices="[1 4]"/>
  <block type="Outport" name="y"/>
  <line from="v" to="sel"/>
  <line from="sel" to="y"/>
</diagram>
