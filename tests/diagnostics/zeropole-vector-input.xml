<!-- A ZeroPole fed a vector: it is single-input. -->
<diagram name="m">
  <block type="Constant" name="r" value="[1 2]"/>
  <block type="ZeroPole" name="s" poles="-3"/>
  <block type="Outport" name="y"/>
  <line from="r" to="s"/>
  <line from="s" to="y"/>
</diagram>
