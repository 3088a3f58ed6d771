<?xml version="1.0" encoding="UTF-8"?>
<!-- A FromWorkspace whose times depend on a tunable parameter. -->
<diagram name="m">
  <param name="t1" value="1"/>
  <block type="FromWorkspace" name="tab" time="[0 t1]" values="[0 1]"/>
  <block type="Outport" name="y"/>
  <line from="tab" to="y"/>
</diagram>
