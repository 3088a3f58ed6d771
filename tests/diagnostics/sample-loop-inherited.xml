<!-- A loop of blocks that all inherit their sample time. -->
<diagram name="m">
  <block type="Sum" name="s" signs="++"/>
  <block type="Constant" name="c" value="1"/>
  <block type="UnitDelay" name="d"/>
  <block type="Outport" name="y"/>
  <line from="c" to="s:1"/>
  <line from="d" to="s:2"/>
  <line from="s" to="d"/>
  <line from="d" to="y"/>
</diagram>
