<!-- A SecondOrderIntegrator whose limit is not a number. -->
<diagram name="m">
  <block type="Constant" name="r" value="-1"/>
  <block type="SecondOrderIntegrator" name="s" xlower="0/0"/>
  <block type="Outport" name="y"/>
  <block type="Outport" name="dy"/>
  <line from="r" to="s"/>
  <line from="s:1" to="y"/>
  <line from="s:2" to="dy"/>
</diagram>
