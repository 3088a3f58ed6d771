<!-- An IntervalTest whose end is neither closed nor open. -->
<diagram name="m">
  <block type="Constant" name="v" value="1"/>
  <block type="IntervalTest" name="it" upperend="half"/>
  <block type="Outport" name="y"/>
  <line from="v" to="it"/>
  <line from="it" to="y"/>
</diagram>
