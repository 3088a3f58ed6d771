<?xml version="1.0" encoding="UTF-8"?>
<diagram name="ball">
  <!-- A ball dropped from 10 m bounces with restitution 0.8: h' = v,
       v' = -g; when h falls through 0, v restarts at -0.8 times its value
       just before (the velocity Integrator's state port).  The impacts
       fall between the grid's points; the reference is the exact
       piecewise parabola (ball_ref.py). -->
  <solver method="rk4" step="0.01" stop="10"/>
  <block type="Constant" name="g" value="-9.81"/>
  <block type="Integrator" name="v" ic="0" reset="falling" icsource="external"
         stateport="yes"/>
  <block type="Integrator" name="h" ic="10"/>
  <block type="Gain" name="rebound" k="-0.8"/>
  <block type="Outport" name="height"/>
  <block type="Outport" name="velocity"/>
  <line from="g" to="v:1"/>
  <line from="h" to="v:2"/>
  <line from="rebound" to="v:3"/>
  <line from="v:2" to="rebound"/>
  <line from="v:1" to="h"/>
  <line from="h" to="height"/>
  <line from="v:1" to="velocity"/>
</diagram>
