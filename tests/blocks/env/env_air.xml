<?xml version="1.0" encoding="UTF-8"?>
<!--
  AirData and MatrixMultiply over inputs read from env_air.in.csv
  (make_refs.py, NumPy's random numbers and a few chosen rows: no
  wind, still air, a velocity straight along each axis).  A is 12 wide:
  3 x 4 for mm3 and mm3t, 4 x 3 for mm4 and mm4t.  One row per second,
  held.
-->
<diagram name="env_air">
  <solver method="rk4" step="1" stop="199"/>
  <block type="Inport" name="vb" width="3"/>
  <block type="Inport" name="C" width="9"/>
  <block type="Inport" name="wind" width="3"/>
  <block type="Inport" name="rho"/>
  <block type="Inport" name="a"/>
  <block type="Inport" name="A" width="12"/>
  <block type="Inport" name="u3" width="3"/>
  <block type="Inport" name="u4" width="4"/>
  <block type="AirData" name="air"/>
  <block type="MatrixMultiply" name="mm3"/>
  <block type="MatrixMultiply" name="mm3t" transpose="yes"/>
  <block type="MatrixMultiply" name="mm4" rows="4"/>
  <block type="MatrixMultiply" name="mm4t" rows="4" transpose="yes"/>
  <block type="Outport" name="v_air"/>
  <block type="Outport" name="V"/>
  <block type="Outport" name="alpha"/>
  <block type="Outport" name="beta"/>
  <block type="Outport" name="qbar"/>
  <block type="Outport" name="mach"/>
  <block type="Outport" name="y_mm3"/>
  <block type="Outport" name="y_mm3t"/>
  <block type="Outport" name="y_mm4"/>
  <block type="Outport" name="y_mm4t"/>
  <line from="vb" to="air:1"/>
  <line from="C" to="air:2"/>
  <line from="wind" to="air:3"/>
  <line from="rho" to="air:4"/>
  <line from="a" to="air:5"/>
  <line from="A" to="mm3:1"/>
  <line from="u4" to="mm3:2"/>
  <line from="A" to="mm3t:1"/>
  <line from="u3" to="mm3t:2"/>
  <line from="A" to="mm4:1"/>
  <line from="u3" to="mm4:2"/>
  <line from="A" to="mm4t:1"/>
  <line from="u4" to="mm4t:2"/>
  <line from="air:1" to="v_air"/>
  <line from="air:2" to="V"/>
  <line from="air:3" to="alpha"/>
  <line from="air:4" to="beta"/>
  <line from="air:5" to="qbar"/>
  <line from="air:6" to="mach"/>
  <line from="mm3" to="y_mm3"/>
  <line from="mm3t" to="y_mm3t"/>
  <line from="mm4" to="y_mm4"/>
  <line from="mm4t" to="y_mm4t"/>
</diagram>
