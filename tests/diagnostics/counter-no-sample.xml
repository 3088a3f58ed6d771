<!-- A Counter without a discrete sample time: it counts sample hits. -->
<diagram name="m">
  <block type="Counter" name="s"/>
  <block type="Outport" name="y"/>
  <line from="s" to="y"/>
</diagram>
