<!-- A param may use only the params defined above it. -->
<diagram name="m">
  <param name="wn2" value="wn^2"/>
  <param name="wn" value="2"/>
  <block type="Clock" name="c"/>
  <block type="Outport" name="y"/>
  <line from="c" to="y"/>
</diagram>
