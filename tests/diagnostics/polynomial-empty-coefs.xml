<!-- A Polynomial without coefficients. -->
<diagram name="m">
  <block type="Constant" name="v" value="1.5"/>
  <block type="Polynomial" name="p" coefs="[]"/>
  <block type="Outport" name="y"/>
  <line from="v" to="p"/>
  <line from="p" to="y"/>
</diagram>
