<?xml version="1.0" encoding="UTF-8"?>
<!-- A FromWorkspace that holds between its times and extrapolates linearly. -->
<diagram name="m">
  <block type="FromWorkspace" name="tab" time="[0 1]" values="[0 1]"
         interp="hold" extrap="linear"/>
  <block type="Outport" name="y"/>
  <line from="tab" to="y"/>
</diagram>
