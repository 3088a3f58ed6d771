<!-- A BandLimitedWhiteNoise with a negative noise power. -->
<diagram name="m">
  <block type="BandLimitedWhiteNoise" name="s" power="-0.1" sample="0.1"/>
  <block type="Outport" name="y"/>
  <line from="s" to="y"/>
</diagram>
