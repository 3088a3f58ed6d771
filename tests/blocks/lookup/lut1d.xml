<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by make_refs.py: every interpolation and extrapolation of a
     Lookup1D over one non-uniform table, u swept from beyond the first
     breakpoint to beyond the last; and a vector input. -->
<diagram name="lut1d">
  <solver method="rk4" step="0.01" stop="7"/>
  <block type="Ramp" name="u" slope="1" start="0" initial="-1.503"/>
  <block type="Sine" name="v" amplitude="3" frequency="1.3" bias="2"/>
  <block type="Lookup1D" name="y_flat_clip_f" bp="[0.0 0.5 1.25 2.0 3.0 3.5 4.0]" table="[0.2 1.1 0.4 2.0 1.5 1.7 0.3]" interp="flat" extrap="clip"/>
  <block type="Outport" name="y_flat_clip"/>
  <block type="Lookup1D" name="y_nearest_clip_f" bp="[0.0 0.5 1.25 2.0 3.0 3.5 4.0]" table="[0.2 1.1 0.4 2.0 1.5 1.7 0.3]" interp="nearest" extrap="clip"/>
  <block type="Outport" name="y_nearest_clip"/>
  <block type="Lookup1D" name="y_linear_clip_f" bp="[0.0 0.5 1.25 2.0 3.0 3.5 4.0]" table="[0.2 1.1 0.4 2.0 1.5 1.7 0.3]" interp="linear" extrap="clip"/>
  <block type="Outport" name="y_linear_clip"/>
  <block type="Lookup1D" name="y_linear_linear_f" bp="[0.0 0.5 1.25 2.0 3.0 3.5 4.0]" table="[0.2 1.1 0.4 2.0 1.5 1.7 0.3]" interp="linear" extrap="linear"/>
  <block type="Outport" name="y_linear_linear"/>
  <block type="Lookup1D" name="y_spline_clip_f" bp="[0.0 0.5 1.25 2.0 3.0 3.5 4.0]" table="[0.2 1.1 0.4 2.0 1.5 1.7 0.3]" interp="spline" extrap="clip"/>
  <block type="Outport" name="y_spline_clip"/>
  <block type="Lookup1D" name="y_spline_linear_f" bp="[0.0 0.5 1.25 2.0 3.0 3.5 4.0]" table="[0.2 1.1 0.4 2.0 1.5 1.7 0.3]" interp="spline" extrap="linear"/>
  <block type="Outport" name="y_spline_linear"/>
  <block type="Lookup1D" name="y_natural_clip_f" bp="[0.0 0.5 1.25 2.0 3.0 3.5 4.0]" table="[0.2 1.1 0.4 2.0 1.5 1.7 0.3]" interp="natural" extrap="clip"/>
  <block type="Outport" name="y_natural_clip"/>
  <block type="Lookup1D" name="y_natural_linear_f" bp="[0.0 0.5 1.25 2.0 3.0 3.5 4.0]" table="[0.2 1.1 0.4 2.0 1.5 1.7 0.3]" interp="natural" extrap="linear"/>
  <block type="Outport" name="y_natural_linear"/>
  <block type="Lookup1D" name="y_akima_clip_f" bp="[0.0 0.5 1.25 2.0 3.0 3.5 4.0]" table="[0.2 1.1 0.4 2.0 1.5 1.7 0.3]" interp="akima" extrap="clip"/>
  <block type="Outport" name="y_akima_clip"/>
  <block type="Lookup1D" name="y_akima_linear_f" bp="[0.0 0.5 1.25 2.0 3.0 3.5 4.0]" table="[0.2 1.1 0.4 2.0 1.5 1.7 0.3]" interp="akima" extrap="linear"/>
  <block type="Outport" name="y_akima_linear"/>
  <block type="Lookup1D" name="y_akima2_f" bp="[0.0 0.5 1.25 2.0 3.0 3.5 4.0]" table="[0.0 0.0 0.0 1.0 2.0 2.0 2.0]" interp="akima"/>
  <block type="Outport" name="y_akima2"/>
  <block type="Mux" name="uv"/>
  <block type="Lookup1D" name="y_vec_f" bp="[0.0 0.5 1.25 2.0 3.0 3.5 4.0]" table="[0.2 1.1 0.4 2.0 1.5 1.7 0.3]" interp="spline" extrap="linear"/>
  <block type="Outport" name="y_vec"/>
  <line from="u" to="y_flat_clip_f"/>
  <line from="y_flat_clip_f" to="y_flat_clip"/>
  <line from="u" to="y_nearest_clip_f"/>
  <line from="y_nearest_clip_f" to="y_nearest_clip"/>
  <line from="u" to="y_linear_clip_f"/>
  <line from="y_linear_clip_f" to="y_linear_clip"/>
  <line from="u" to="y_linear_linear_f"/>
  <line from="y_linear_linear_f" to="y_linear_linear"/>
  <line from="u" to="y_spline_clip_f"/>
  <line from="y_spline_clip_f" to="y_spline_clip"/>
  <line from="u" to="y_spline_linear_f"/>
  <line from="y_spline_linear_f" to="y_spline_linear"/>
  <line from="u" to="y_natural_clip_f"/>
  <line from="y_natural_clip_f" to="y_natural_clip"/>
  <line from="u" to="y_natural_linear_f"/>
  <line from="y_natural_linear_f" to="y_natural_linear"/>
  <line from="u" to="y_akima_clip_f"/>
  <line from="y_akima_clip_f" to="y_akima_clip"/>
  <line from="u" to="y_akima_linear_f"/>
  <line from="y_akima_linear_f" to="y_akima_linear"/>
  <line from="u" to="y_akima2_f"/>
  <line from="y_akima2_f" to="y_akima2"/>
  <line from="u" to="uv:1"/>
  <line from="v" to="uv:2"/>
  <line from="uv" to="y_vec_f"/>
  <line from="y_vec_f" to="y_vec"/>
</diagram>
