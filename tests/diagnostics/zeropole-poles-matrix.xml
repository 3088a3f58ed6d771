<!-- A ZeroPole whose poles are a matrix, not a vector. -->
<diagram name="m">
  <block type="Step" name="r"/>
  <block type="ZeroPole" name="s" poles="[-1 -2; -3 -4]"/>
  <block type="Outport" name="y"/>
  <line from="r" to="s"/>
  <line from="s" to="y"/>
</diagram>
