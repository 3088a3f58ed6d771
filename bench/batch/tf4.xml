<?xml version="1.0" encoding="UTF-8"?>
<!--
  The batch benchmarks' smallest model: one fourth-order transfer
  function (the denominator of the Kvasnica model, diagrams/
  kvasnica_longitudinal.xml) driven by a unit Step at t = 0: 4 states,
  the model of the 4-state throughput target (bench/gpu/run.sh).
-->
<diagram name="tf4">
  <solver method="rk4" step="0.01" stop="30"/>
  <param name="den" value="[1 1.1338 62.7975 28.6585 4.09291]"/>
  <param name="gain" value="5"/>
  <block type="Step" name="throttle" time="0" after="1"/>
  <block type="TransferFcn" name="V" num="gain*[1 1.12 62.782 25.32]" den="den"/>
  <block type="Outport" name="dV"/>
  <line from="throttle" to="V"/>
  <line from="V" to="dV"/>
</diagram>
