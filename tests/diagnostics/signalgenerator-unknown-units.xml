<!-- A SignalGenerator whose frequency unit is neither rad/s nor Hz. -->
<diagram name="m">
  <block type="SignalGenerator" name="s" units="rpm"/>
  <block type="Outport" name="y"/>
  <line from="s" to="y"/>
</diagram>
