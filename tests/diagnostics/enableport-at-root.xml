<!-- An EnablePort outside any subsystem enables nothing. -->
<diagram name="m">
  <block type="Sine" name="s"/>
  <block type="EnablePort" name="en"/>
  <block type="Outport" name="y"/>
  <line from="s" to="en"/>
  <line from="s" to="y"/>
</diagram>
