<?xml version="1.0" encoding="UTF-8"?>
<!-- Lookup tables on every backend: a tunable gain scales the swept
     input, so a batch sweeps it; the tables feed an Integrator so the
     model has a state to step.  1-D spline with a vector input, 2-D
     natural spline, 3-D linear, 1-D Akima. -->
<diagram name="lut_sweep">
  <solver method="rk4" step="0.01" stop="4"/>
  <param name="gain" value="1"/>
  <block type="Ramp" name="ramp" slope="1.5" start="0" initial="-1.003"/>
  <block type="Gain" name="u" k="gain"/>
  <block type="Sine" name="v" amplitude="2.5" frequency="2.1" bias="1.5"/>
  <block type="Mux" name="uv"/>
  <block type="Lookup1D" name="curve" bp="[0 0.5 1.25 2 3 3.5 4]"
         table="[0.2 1.1 0.4 2.0 1.5 1.7 0.3]" interp="spline" extrap="linear"/>
  <block type="Lookup1D" name="akima" bp="[0 0.5 1.25 2 3 3.5 4]"
         table="[0.2 1.1 0.4 2.0 1.5 1.7 0.3]" interp="akima"/>
  <block type="Lookup2D" name="surface" bp1="[-1 0 0.7 1.5 2.5 4]" bp2="[0 1 1.8 3]"
         table="[1 2 3 4; 2 3 1 5; 3 4 5 7; 0 1 2 1; 2 2 3 3; 1 0 1 2]"
         interp="natural" extrap="linear"/>
  <block type="LookupND" name="cube" dims="3" bp1="[0 1 2]" bp2="[0 1 3]" bp3="[-1 1]"
         table="[1 2; 3 4; 5 6; 2 3; 4 5; 6 7; 0 1; 1 0; 2 2]" extrap="linear"/>
  <block type="Sum" name="total" signs="++++"/>
  <block type="Integrator" name="area"/>
  <block type="Outport" name="y_curve"/>
  <block type="Outport" name="y_surface"/>
  <block type="Outport" name="y_cube"/>
  <block type="Outport" name="y_area"/>
  <line from="ramp" to="u"/>
  <line from="u" to="uv:1"/>
  <line from="v" to="uv:2"/>
  <line from="uv" to="curve"/>
  <line from="u" to="akima"/>
  <line from="u" to="surface:1"/>
  <line from="v" to="surface:2"/>
  <line from="u" to="cube:1"/>
  <line from="v" to="cube:2"/>
  <line from="akima" to="cube:3"/>
  <line from="curve" to="total:1"/>
  <line from="surface" to="total:2"/>
  <line from="cube" to="total:3"/>
  <line from="akima" to="total:4"/>
  <line from="total" to="area"/>
  <line from="curve" to="y_curve"/>
  <line from="surface" to="y_surface"/>
  <line from="cube" to="y_cube"/>
  <line from="area" to="y_area"/>
</diagram>
