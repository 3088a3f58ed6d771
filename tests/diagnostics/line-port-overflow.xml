<!-- Port numbers too large for an int are no ports, not port 1 or -1. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Outport" name="y"/>
  <block type="Outport" name="z"/>
  <line from="c" to="y:4294967297"/>
  <line from="c" to="z:99999999999999999999"/>
</diagram>
