<?xml version="1.0" encoding="UTF-8"?>
<!-- Delays with an external initial condition (icsource="external", the
     last input): d3 delays a sine by 3 hits of 0.05 s and starts from the
     constant g; dr delays it by 2 hits, starts from a second sine's value
     at the first hit, and a rising reset at 0.45 s takes that sine's value
     again.  delayic_ref.py computes both hit by hit. -->
<diagram name="delayic">
  <solver method="rk4" step="0.01" stop="1"/>
  <param name="g" value="0.75"/>
  <block type="Sine" name="src" frequency="3"/>
  <block type="Sine" name="x0" frequency="5" phase="0.3" bias="1"/>
  <block type="Constant" name="c" value="g"/>
  <block type="Step" name="r" time="0.42"/>
  <block type="Delay" name="d3" length="3" icsource="external" sample="0.05"/>
  <block type="Delay" name="dr" length="2" reset="rising" icsource="external"
         sample="0.05"/>
  <block type="Outport" name="y3"/>
  <block type="Outport" name="yr"/>
  <line from="src" to="d3:1"/>
  <line from="c" to="d3:2"/>
  <line from="src" to="dr:1"/>
  <line from="r" to="dr:2"/>
  <line from="x0" to="dr:3"/>
  <line from="d3" to="y3"/>
  <line from="dr" to="yr"/>
</diagram>
