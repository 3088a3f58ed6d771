<!-- A Delay whose reset input is neither scalar nor as wide as its input. -->
<diagram name="m">
  <block type="Constant" name="u" value="[1 2]"/>
  <block type="Constant" name="r" value="[1 2 3]"/>
  <block type="Delay" name="f" length="2" reset="rising" sample="0.1"/>
  <block type="Outport" name="y"/>
  <line from="u" to="f:1"/>
  <line from="r" to="f:2"/>
  <line from="f" to="y"/>
</diagram>
