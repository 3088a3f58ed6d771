<!-- A denominator whose coefficients are all zero. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="TransferFcn" name="tf" num="1" den="[0 0]"/>
  <block type="Outport" name="y"/>
  <line from="c" to="tf"/>
  <line from="tf" to="y"/>
</diagram>
