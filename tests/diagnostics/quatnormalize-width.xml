<!-- A QuatNormalize fed a 3-vector, not a quaternion. -->
<diagram name="m">
  <block type="Constant" name="a" value="[1 2 3]"/>
  <block type="QuatNormalize" name="s"/>
  <block type="Outport" name="y"/>
  <line from="a" to="s"/>
  <line from="s" to="y"/>
</diagram>
