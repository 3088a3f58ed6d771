<!-- A RepeatingSequence whose times start at 1, not 0. -->
<diagram name="m">
  <block type="RepeatingSequence" name="s" time="[1 2]" values="[0 1]"/>
  <block type="Outport" name="y"/>
  <line from="s" to="y"/>
</diagram>
