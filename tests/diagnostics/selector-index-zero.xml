<!-- Selector indices count from 1, as in MATLAB: 0 is no index. -->
<diagram name="m">
  <block type="Constant" name="v" value="[1 2 3]"/>
  <block type="Selector" name="sel" indices="[0 1]"/>
  <block type="Outport" name="y"/>
  <line from="v" to="sel"/>
  <line from="sel" to="y"/>
</diagram>
