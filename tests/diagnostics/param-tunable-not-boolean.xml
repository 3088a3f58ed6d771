<!-- tunable is "true" or "false". -->
<diagram name="m">
  <param name="k" value="2" tunable="yes"/>
  <block type="Clock" name="c"/>
  <block type="Outport" name="y"/>
  <line from="c" to="y"/>
</diagram>
