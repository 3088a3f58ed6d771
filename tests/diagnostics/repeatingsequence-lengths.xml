<!-- A RepeatingSequence with 3 times and 2 values. -->
<diagram name="m">
  <block type="RepeatingSequence" name="s" time="[0 1 2]" values="[0 1]"/>
  <block type="Outport" name="y"/>
  <line from="s" to="y"/>
</diagram>
