<!-- The data inputs of a Switch have widths 2 and 3: neither is 1, and
     they differ. -->
<diagram name="m">
  <block type="Constant" name="a" value="[1 2]"/>
  <block type="Constant" name="b" value="[1 2 3]"/>
  <block type="Clock" name="c"/>
  <block type="Switch" name="sw"/>
  <block type="Outport" name="y"/>
  <line from="a" to="sw:1"/>
  <line from="c" to="sw:2"/>
  <line from="b" to="sw:3"/>
  <line from="sw" to="y"/>
</diagram>
