<!-- A MultiportSwitch whose data inputs have widths 3 and 2. -->
<diagram name="m">
  <block type="Constant" name="c" value="1"/>
  <block type="Constant" name="a" value="[1 2 3]"/>
  <block type="Constant" name="b" value="[1 2]"/>
  <block type="MultiportSwitch" name="sw"/>
  <block type="Outport" name="y"/>
  <line from="c" to="sw:1"/>
  <line from="a" to="sw:2"/>
  <line from="b" to="sw:3"/>
  <line from="sw" to="y"/>
</diagram>
