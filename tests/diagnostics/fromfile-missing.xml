<!-- A FromFile whose file does not exist. -->
<diagram name="m">
  <block type="FromFile" name="tab" file="fromfile-missing.xml.csv"/>
  <block type="Outport" name="y"/>
  <line from="tab" to="y"/>
</diagram>
