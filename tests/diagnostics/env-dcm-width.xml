<!-- A DcmToEuler fed a quaternion: it takes a DCM of 9. -->
<diagram name="m">
  <block type="Constant" name="q" value="[1 0 0 0]"/>
  <block type="DcmToEuler" name="c2e"/>
  <block type="Outport" name="y"/>
  <line from="q" to="c2e"/>
  <line from="c2e" to="y"/>
</diagram>
