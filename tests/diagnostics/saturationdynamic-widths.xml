<!-- A SaturationDynamic whose limits have widths 2 and 3. -->
<diagram name="m">
  <block type="Constant" name="up" value="[1 2]"/>
  <block type="Sine" name="u"/>
  <block type="Constant" name="lo" value="[0 0 0]"/>
  <block type="SaturationDynamic" name="s"/>
  <block type="Outport" name="y"/>
  <line from="up" to="s:1"/>
  <line from="u" to="s:2"/>
  <line from="lo" to="s:3"/>
  <line from="s" to="y"/>
</diagram>
