<!-- A SecondOrderIntegrator whose lower limit on x is above its upper one. -->
<diagram name="m">
  <block type="Constant" name="r" value="-1"/>
  <block type="SecondOrderIntegrator" name="s" xupper="0" xlower="1"/>
  <block type="Outport" name="y"/>
  <block type="Outport" name="dy"/>
  <line from="r" to="s"/>
  <line from="s:1" to="y"/>
  <line from="s:2" to="dy"/>
</diagram>
