<!-- A DiscreteZeroPole with more zeros than poles. -->
<diagram name="m">
  <block type="Sine" name="s"/>
  <block type="DiscreteZeroPole" name="f" zeros="[0.5 0.2]" poles="0.9" sample="0.1"/>
  <block type="Outport" name="y"/>
  <line from="s" to="f"/>
  <line from="f" to="y"/>
</diagram>
