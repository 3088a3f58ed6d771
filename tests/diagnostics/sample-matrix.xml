<!-- A sample time is a period or [period offset]. -->
<diagram name="m">
  <block type="Sine" name="s"/>
  <block type="ZeroOrderHold" name="d" sample="[0.1 0 0]"/>
  <block type="Outport" name="y"/>
  <line from="s" to="d"/>
  <line from="d" to="y"/>
</diagram>
