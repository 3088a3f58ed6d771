<!-- A RepeatingSequence whose times are all 0: no period. -->
<diagram name="m">
  <block type="RepeatingSequence" name="s" time="[0 0]" values="[0 1]"/>
  <block type="Outport" name="y"/>
  <line from="s" to="y"/>
</diagram>
