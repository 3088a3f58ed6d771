<!-- A MinMaxRunningResettable whose function is neither min nor max. -->
<diagram name="m">
  <block type="Sine" name="u"/>
  <block type="Constant" name="r" value="0"/>
  <block type="MinMaxRunningResettable" name="s" function="mean"/>
  <block type="Outport" name="y"/>
  <line from="u" to="s:1"/>
  <line from="r" to="s:2"/>
  <line from="s" to="y"/>
</diagram>
