<!-- A Delay of a fractional number of samples. -->
<diagram name="m">
  <block type="Sine" name="s"/>
  <block type="Delay" name="f" length="2.5" sample="0.1"/>
  <block type="Outport" name="y"/>
  <line from="s" to="f"/>
  <line from="f" to="y"/>
</diagram>
