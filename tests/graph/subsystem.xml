<?xml version="1.0" encoding="UTF-8"?>
<!--
  blockc graph: nested subsystems (clusters; their ports are wired
  through), root Inport and Outports, a Demux (port numbers on both ends
  of an edge), a value cut short and a block with more than three
  parameters.
-->
<diagram name="graph_subsystem">
  <block type="Inport" name="u"/>
  <block type="Sine" name="wave" amplitude="2" frequency="3" phase="0.5"
         bias="1"/>
  <subsystem name="ctl">
    <block type="Inport" name="r" port="1"/>
    <block type="Inport" name="y" port="2"/>
    <block type="Sum" name="e" signs="+-"/>
    <subsystem name="inner">
      <block type="Inport" name="x"/>
      <block type="TransferFcn" name="lag" num="1"
             den="[0.001 0.002 0.003 0.004 1]"/>
      <block type="Outport" name="z"/>
      <line from="x" to="lag"/>
      <line from="lag" to="z"/>
    </subsystem>
    <block type="Outport" name="v" port="1"/>
    <line from="r" to="e:1"/>
    <line from="y" to="e:2"/>
    <line from="e" to="inner"/>
    <line from="inner" to="v"/>
  </subsystem>
  <block type="Mux" name="mux"/>
  <block type="Demux" name="split"/>
  <block type="Outport" name="y1"/>
  <block type="Outport" name="y2" port="1"/>
  <line from="u" to="ctl:1"/>
  <line from="wave" to="ctl:2"/>
  <line from="ctl" to="mux:1"/>
  <line from="wave" to="mux:2"/>
  <line from="mux" to="split"/>
  <line from="split:1" to="y1"/>
  <line from="split:2" to="y2"/>
</diagram>
