<?xml version="1.0" encoding="UTF-8"?>
<!-- A FromWorkspace whose times go back. -->
<diagram name="m">
  <block type="FromWorkspace" name="tab" time="[0 2 1]" values="[0 1 2]"/>
  <block type="Outport" name="y"/>
  <line from="tab" to="y"/>
</diagram>
