<!-- Two params with the same name. -->
<diagram name="m">
  <param name="k" value="1"/>
  <param name="k" value="2"/>
  <block type="Clock" name="c"/>
  <block type="Gain" name="g" k="k"/>
  <block type="Outport" name="y"/>
  <line from="c" to="g"/>
  <line from="g" to="y"/>
</diagram>
