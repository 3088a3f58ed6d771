<!-- A Quantizer's interval must be > 0. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Quantizer" name="q" interval="0"/>
  <block type="Outport" name="y"/>
  <line from="c" to="q"/>
  <line from="q" to="y"/>
</diagram>
