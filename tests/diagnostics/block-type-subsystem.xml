<!-- Subsystems have an element of their own. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Subsystem" name="sub"/>
  <block type="Outport" name="y"/>
  <line from="c" to="y"/>
</diagram>
