<!-- A TappedDelay whose ic has neither 1 nor length elements. -->
<diagram name="m">
  <block type="Sine" name="s"/>
  <block type="TappedDelay" name="f" length="3" ic="[1 2]" sample="0.1"/>
  <block type="Outport" name="y"/>
  <line from="s" to="f"/>
  <line from="f" to="y"/>
</diagram>
