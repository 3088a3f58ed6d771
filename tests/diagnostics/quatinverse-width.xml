<!-- A QuatInverse fed a scalar, not a quaternion. -->
<diagram name="m">
  <block type="Constant" name="a" value="2"/>
  <block type="QuatInverse" name="s"/>
  <block type="Outport" name="y"/>
  <line from="a" to="s"/>
  <line from="s" to="y"/>
</diagram>
