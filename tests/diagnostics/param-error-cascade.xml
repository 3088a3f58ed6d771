<!-- A param whose value is wrong is reported once, not again where used. -->
<diagram name="m">
  <param name="k" value="2 *"/>
  <block type="Clock" name="c"/>
  <block type="Gain" name="g" k="k"/>
  <block type="Outport" name="y"/>
  <line from="c" to="g"/>
  <line from="g" to="y"/>
</diagram>
