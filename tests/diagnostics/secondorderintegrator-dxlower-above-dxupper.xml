<!-- A SecondOrderIntegrator whose lower limit on dx/dt is above its upper one. -->
<diagram name="m">
  <block type="Constant" name="r" value="-1"/>
  <block type="SecondOrderIntegrator" name="s" dxupper="-1" dxlower="1"/>
  <block type="Outport" name="y"/>
  <block type="Outport" name="dy"/>
  <line from="r" to="s"/>
  <line from="s:1" to="y"/>
  <line from="s:2" to="dy"/>
</diagram>
