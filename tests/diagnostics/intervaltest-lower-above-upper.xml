<!-- An IntervalTest whose lower bound is above its upper bound in element 2. -->
<diagram name="m">
  <block type="Constant" name="v" value="[1 2]"/>
  <block type="IntervalTest" name="it" lower="[0 1]" upper="[1 0.5]"/>
  <block type="Outport" name="y"/>
  <line from="v" to="it"/>
  <line from="it" to="y"/>
</diagram>
