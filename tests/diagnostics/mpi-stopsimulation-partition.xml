<?xml version="1.0" encoding="UTF-8"?>
<!-- A StopSimulation outside rank 0, which holds the Outputs struct. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="CompareToConstant" name="late" operator=">=" constant="1"
         partition="1"/>
  <block type="StopSimulation" name="stop" partition="1"/>
  <block type="Outport" name="y"/>
  <line from="c" to="late"/>
  <line from="late" to="stop"/>
  <line from="c" to="y"/>
</diagram>
