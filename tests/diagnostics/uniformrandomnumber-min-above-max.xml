<!-- A UniformRandomNumber whose minimum is above its maximum. -->
<diagram name="m">
  <block type="UniformRandomNumber" name="s" minimum="1" maximum="0" sample="0.1"/>
  <block type="Outport" name="y"/>
  <line from="s" to="y"/>
</diagram>
