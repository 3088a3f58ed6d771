<!-- Every wiring mistake of a file is reported, not just the first. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Gain" name="g" k="2"/>
  <block type="Gain" name="g" k="3"/>
  <block type="Integral" name="i"/>
  <block type="Outport" name="y"/>
  <line from="c" to="g"/>
  <line from="h" to="y"/>
  <line from="g" to="z"/>
</diagram>
