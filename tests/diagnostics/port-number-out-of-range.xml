<!-- Port 3 in a system with two Outports. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Outport" name="y1" port="1"/>
  <block type="Outport" name="y2" port="3"/>
  <line from="c" to="y1"/>
  <line from="c" to="y2"/>
</diagram>
