<!-- A required parameter left out: TransferFcn needs num and den. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="TransferFcn" name="tf" num="1"/>
  <block type="Outport" name="y"/>
  <line from="c" to="tf"/>
  <line from="tf" to="y"/>
</diagram>
