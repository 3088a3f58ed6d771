<!-- Names become C identifiers: no '-', no leading digit. -->
<diagram name="m">
  <param name="2k" value="2"/>
  <block type="Clock" name="c"/>
  <block type="Gain" name="my-gain" k="2"/>
  <block type="Outport" name="y"/>
  <line from="c" to="my-gain"/>
  <line from="my-gain" to="y"/>
</diagram>
