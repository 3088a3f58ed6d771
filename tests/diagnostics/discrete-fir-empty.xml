<!-- A DiscreteFIR without coefficients. -->
<diagram name="m">
  <block type="Sine" name="s"/>
  <block type="DiscreteFIR" name="f" num="[]" sample="0.1"/>
  <block type="Outport" name="y"/>
  <line from="s" to="f"/>
  <line from="f" to="y"/>
</diagram>
