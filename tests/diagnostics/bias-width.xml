<!-- A Bias of 3 elements on an input of width 2. -->
<diagram name="m">
  <block type="Constant" name="v" value="[1 2]"/>
  <block type="Bias" name="b" bias="[1 2 3]"/>
  <block type="Outport" name="y"/>
  <line from="v" to="b"/>
  <line from="b" to="y"/>
</diagram>
