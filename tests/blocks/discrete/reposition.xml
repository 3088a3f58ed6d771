<?xml version="1.0" encoding="UTF-8"?>
<!--
  Integrators with an external reset and initial-condition port: the
  instructor station's reposition.  'moved' starts from its ic port (5)
  and is set to 5 when 'kick' rises at t = 1; 'wave' integrates cos t
  from its ic (-1) and restarts from it when 'drop' falls at t = 1.5.
  The reference, reposition_ref.csv, is the exact solution
  (reposition_ref.py).
-->
<diagram name="reposition">
  <solver method="rk4" step="0.01" stop="3"/>
  <param name="where" value="5"/>
  <block type="Constant" name="one" value="1"/>
  <block type="Step" name="kick" time="1"/>
  <block type="Constant" name="where" value="where"/>
  <block type="Integrator" name="moved" reset="rising" icsource="external"/>
  <block type="Sine" name="c" phase="pi/2"/>
  <block type="Step" name="drop" time="1.5" before="1" after="0"/>
  <block type="Integrator" name="wave" ic="-1" reset="falling"/>
  <block type="Mux" name="all" inputs="2"/>
  <block type="Outport" name="y"/>
  <line from="one" to="moved:1"/>
  <line from="kick" to="moved:2"/>
  <line from="where" to="moved:3"/>
  <line from="c" to="wave:1"/>
  <line from="drop" to="wave:2"/>
  <line from="moved" to="all:1"/>
  <line from="wave" to="all:2"/>
  <line from="all" to="y"/>
</diagram>
