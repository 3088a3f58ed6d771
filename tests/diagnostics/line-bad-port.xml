<!-- Port numbers start at 1: "g:0" is no port. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Gain" name="g" k="2"/>
  <block type="Outport" name="y"/>
  <line from="c" to="g:0"/>
  <line from="g" to="y"/>
</diagram>
