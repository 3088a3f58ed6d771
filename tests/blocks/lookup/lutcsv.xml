<?xml version="1.0" encoding="UTF-8"?>
<!-- Tables from CSV files (data/, written by make_refs.py), one of each
     layout: Lookup1D rows of breakpoint and value, Lookup2D a matrix
     with bp2 on top and bp1 down the left, LookupND one row per grid
     point.  The tables are those of lut1d and lut2d. -->
<diagram name="lutcsv">
  <solver method="rk4" step="0.01" stop="7"/>
  <block type="Ramp" name="u1" slope="1" start="0" initial="-2.003"/>
  <block type="Sine" name="u2" amplitude="3" frequency="2.3" bias="2.1"/>
  <block type="Lookup1D" name="curve" file="data/curve.csv" interp="akima" extrap="linear"/>
  <block type="Lookup2D" name="surface" file="data/surface.csv" interp="spline" extrap="linear"/>
  <block type="LookupND" name="grid" dims="2" file="data/grid.csv"/>
  <block type="Outport" name="c_akima"/>
  <block type="Outport" name="s_spline"/>
  <block type="Outport" name="g_linear"/>
  <line from="u1" to="curve"/>
  <line from="u1" to="surface:1"/>
  <line from="u2" to="surface:2"/>
  <line from="u1" to="grid:1"/>
  <line from="u2" to="grid:2"/>
  <line from="curve" to="c_akima"/>
  <line from="surface" to="s_spline"/>
  <line from="grid" to="g_linear"/>
</diagram>
