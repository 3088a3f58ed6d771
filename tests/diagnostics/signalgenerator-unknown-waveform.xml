<!-- A SignalGenerator with a waveform it does not have. -->
<diagram name="m">
  <block type="SignalGenerator" name="s" waveform="triangle"/>
  <block type="Outport" name="y"/>
  <line from="s" to="y"/>
</diagram>
