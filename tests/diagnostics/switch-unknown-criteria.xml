<!-- A Switch criteria that is none of the three (the MATLAB spelling of
     "not equal" is ~=, and '<' needs &lt; in XML anyway). -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Switch" name="sw" criteria="u2!=0"/>
  <block type="Outport" name="y"/>
  <line from="c" to="sw:1"/>
  <line from="c" to="sw:2"/>
  <line from="c" to="sw:3"/>
  <line from="sw" to="y"/>
</diagram>
