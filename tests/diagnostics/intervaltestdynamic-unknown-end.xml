<!-- An IntervalTestDynamic whose lower end is neither closed nor open. -->
<diagram name="m">
  <block type="Constant" name="up" value="1"/>
  <block type="Sine" name="u"/>
  <block type="Constant" name="lo" value="-1"/>
  <block type="IntervalTestDynamic" name="s" lowerend="half"/>
  <block type="Outport" name="y"/>
  <line from="up" to="s:1"/>
  <line from="u" to="s:2"/>
  <line from="lo" to="s:3"/>
  <line from="s" to="y"/>
</diagram>
