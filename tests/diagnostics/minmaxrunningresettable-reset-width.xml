<!-- A MinMaxRunningResettable of width 2 whose reset input has width 3. -->
<diagram name="m">
  <block type="Constant" name="u" value="[1 2]"/>
  <block type="Constant" name="r" value="[0 0 1]"/>
  <block type="MinMaxRunningResettable" name="s"/>
  <block type="Outport" name="y"/>
  <line from="u" to="s:1"/>
  <line from="r" to="s:2"/>
  <line from="s" to="y"/>
</diagram>
