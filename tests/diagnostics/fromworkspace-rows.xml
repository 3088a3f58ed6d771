<?xml version="1.0" encoding="UTF-8"?>
<!-- A FromWorkspace with fewer rows of values than times. -->
<diagram name="m">
  <block type="FromWorkspace" name="tab" time="[0 1 2]" values="[0 1; 2 3]"/>
  <block type="Outport" name="y"/>
  <line from="tab" to="y"/>
</diagram>
