<!-- Every bad value is reported, not just the first. -->
<diagram name="m">
  <solver step="0"/>
  <block type="Clock" name="c"/>
  <block type="Gain" name="g" k="2 +"/>
  <block type="Mux" name="mx" inputs="0"/>
  <block type="Outport" name="y"/>
  <line from="c" to="g"/>
  <line from="g" to="y"/>
</diagram>
