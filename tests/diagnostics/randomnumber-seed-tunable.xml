<!-- A RandomNumber whose seed is a tunable parameter: the seed is fixed
     when the code is generated. -->
<diagram name="m">
  <param name="sd" value="3"/>
  <block type="RandomNumber" name="s" seed="sd" sample="0.1"/>
  <block type="Outport" name="y"/>
  <line from="s" to="y"/>
</diagram>
