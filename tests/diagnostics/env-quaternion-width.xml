<!-- A QuatToDcm fed three elements: it takes a quaternion of 4. -->
<diagram name="m">
  <block type="Constant" name="v" value="[1 0 0]"/>
  <block type="QuatToDcm" name="q2c"/>
  <block type="Outport" name="y"/>
  <line from="v" to="q2c"/>
  <line from="q2c" to="y"/>
</diagram>
