<!-- A ZeroPole with more zeros than poles: it would differentiate. -->
<diagram name="m">
  <block type="Step" name="r"/>
  <block type="ZeroPole" name="s" zeros="[-1 -2]" poles="-3"/>
  <block type="Outport" name="y"/>
  <line from="r" to="s"/>
  <line from="s" to="y"/>
</diagram>
