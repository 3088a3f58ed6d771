<!-- Every bad line is reported, not just the first. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Gain" name="g" k="2"/>
  <block type="Outport" name="y"/>
  <line from="c" to="g:2"/>
  <line from="c" to="g"/>
  <line from="c" to="g"/>
  <line from="g:3" to="y"/>
</diagram>
