<!-- A Chirp whose target time t1 is 0. -->
<diagram name="m">
  <block type="Chirp" name="s" t1="0"/>
  <block type="Outport" name="y"/>
  <line from="s" to="y"/>
</diagram>
