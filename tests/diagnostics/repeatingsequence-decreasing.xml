<!-- A RepeatingSequence whose times go back. -->
<diagram name="m">
  <block type="RepeatingSequence" name="s" time="[0 2 1]" values="[0 1 2]"/>
  <block type="Outport" name="y"/>
  <line from="s" to="y"/>
</diagram>
