<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by lut1dx.py: Lookup1D's pchip and makima, the spline's
     ends and the extrapolations cubic, constant and nan, u swept from
     beyond the first breakpoint to beyond the last. -->
<diagram name="lut1dx">
  <solver method="rk4" step="0.01" stop="7"/>
  <block type="Ramp" name="u" slope="1" start="0" initial="-1.503"/>
  <block type="Lookup1D" name="pchip_clip_f" bp="[0.0 0.5 1.25 2.0 3.0 3.5 4.0]"
         table="[0.2 1.1 0.4 2.0 1.5 1.7 0.3]" interp="pchip" extrap="clip"/>
  <block type="Outport" name="y_pchip_clip"/>
  <block type="Lookup1D" name="pchip_linear_f"
         bp="[0.0 0.5 1.25 2.0 3.0 3.5 4.0]"
         table="[0.2 1.1 0.4 2.0 1.5 1.7 0.3]" interp="pchip" extrap="linear"/>
  <block type="Outport" name="y_pchip_linear"/>
  <block type="Lookup1D" name="pchip_cubic_f"
         bp="[0.0 0.5 1.25 2.0 3.0 3.5 4.0]"
         table="[0.2 1.1 0.4 2.0 1.5 1.7 0.3]" interp="pchip" extrap="cubic"/>
  <block type="Outport" name="y_pchip_cubic"/>
  <block type="Lookup1D" name="pchip_flat_f" bp="[0.0 0.5 1.25 2.0 3.0 3.5 4.0]"
         table="[0.0 0.0 0.0 1.0 2.0 2.0 2.0]" interp="pchip" extrap="clip"/>
  <block type="Outport" name="y_pchip_flat"/>
  <block type="Lookup1D" name="makima_clip_f"
         bp="[0.0 0.5 1.25 2.0 3.0 3.5 4.0]"
         table="[0.2 1.1 0.4 2.0 1.5 1.7 0.3]" interp="makima" extrap="clip"/>
  <block type="Outport" name="y_makima_clip"/>
  <block type="Lookup1D" name="makima_linear_f"
         bp="[0.0 0.5 1.25 2.0 3.0 3.5 4.0]"
         table="[0.2 1.1 0.4 2.0 1.5 1.7 0.3]" interp="makima" extrap="linear"/>
  <block type="Outport" name="y_makima_linear"/>
  <block type="Lookup1D" name="makima_cubic_f"
         bp="[0.0 0.5 1.25 2.0 3.0 3.5 4.0]"
         table="[0.2 1.1 0.4 2.0 1.5 1.7 0.3]" interp="makima" extrap="cubic"/>
  <block type="Outport" name="y_makima_cubic"/>
  <block type="Lookup1D" name="makima_flat_f"
         bp="[0.0 0.5 1.25 2.0 3.0 3.5 4.0]"
         table="[0.0 0.0 0.0 1.0 2.0 2.0 2.0]" interp="makima" extrap="clip"/>
  <block type="Outport" name="y_makima_flat"/>
  <block type="Lookup1D" name="spline_cubic_f"
         bp="[0.0 0.5 1.25 2.0 3.0 3.5 4.0]"
         table="[0.2 1.1 0.4 2.0 1.5 1.7 0.3]" interp="spline" extrap="cubic"/>
  <block type="Outport" name="y_spline_cubic"/>
  <block type="Lookup1D" name="clamped_clip_f"
         bp="[0.0 0.5 1.25 2.0 3.0 3.5 4.0]"
         table="[0.2 1.1 0.4 2.0 1.5 1.7 0.3]" interp="spline" extrap="clip"
         ends="clamped"/>
  <block type="Outport" name="y_clamped_clip"/>
  <block type="Lookup1D" name="clamped_linear_f"
         bp="[0.0 0.5 1.25 2.0 3.0 3.5 4.0]"
         table="[0.2 1.1 0.4 2.0 1.5 1.7 0.3]" interp="spline" extrap="linear"
         ends="clamped"/>
  <block type="Outport" name="y_clamped_linear"/>
  <block type="Lookup1D" name="clamped_cubic_f"
         bp="[0.0 0.5 1.25 2.0 3.0 3.5 4.0]"
         table="[0.2 1.1 0.4 2.0 1.5 1.7 0.3]" interp="spline" extrap="cubic"
         ends="clamped"/>
  <block type="Outport" name="y_clamped_cubic"/>
  <block type="Lookup1D" name="ends_natural_cubic_f"
         bp="[0.0 0.5 1.25 2.0 3.0 3.5 4.0]"
         table="[0.2 1.1 0.4 2.0 1.5 1.7 0.3]" interp="spline" extrap="cubic"
         ends="natural"/>
  <block type="Outport" name="y_ends_natural_cubic"/>
  <block type="Lookup1D" name="periodic_clip_f"
         bp="[0.0 0.5 1.25 2.0 3.0 3.5 4.0]"
         table="[0.2 1.1 0.4 2.0 1.5 1.7 0.2]" interp="spline" extrap="clip"
         ends="periodic"/>
  <block type="Outport" name="y_periodic_clip"/>
  <block type="Lookup1D" name="periodic_cubic_f"
         bp="[0.0 0.5 1.25 2.0 3.0 3.5 4.0]"
         table="[0.2 1.1 0.4 2.0 1.5 1.7 0.2]" interp="spline" extrap="cubic"
         ends="periodic"/>
  <block type="Outport" name="y_periodic_cubic"/>
  <block type="Lookup1D" name="periodic3_f" bp="[0.0 1.5 4.0]"
         table="[1.0 -0.5 1.0]" interp="spline" extrap="clip" ends="periodic"/>
  <block type="Outport" name="y_periodic3"/>
  <block type="Lookup1D" name="linear_constant_f"
         bp="[0.0 0.5 1.25 2.0 3.0 3.5 4.0]"
         table="[0.2 1.1 0.4 2.0 1.5 1.7 0.3]" interp="linear" extrap="constant"
         fill="-2.5"/>
  <block type="Outport" name="y_linear_constant"/>
  <block type="Lookup1D" name="pchip_constant_f"
         bp="[0.0 0.5 1.25 2.0 3.0 3.5 4.0]"
         table="[0.2 1.1 0.4 2.0 1.5 1.7 0.3]" interp="pchip" extrap="constant"
         fill="7.0"/>
  <block type="Outport" name="y_pchip_constant"/>
  <block type="Lookup1D" name="spline_nan_f" bp="[0.0 0.5 1.25 2.0 3.0 3.5 4.0]"
         table="[0.2 1.1 0.4 2.0 1.5 1.7 0.3]" interp="spline" extrap="nan"/>
  <block type="RelationalOperator" name="spline_nan_isnan" operator="~="/>
  <block type="Outport" name="y_spline_nan"/>
  <line from="u" to="pchip_clip_f"/>
  <line from="pchip_clip_f" to="y_pchip_clip"/>
  <line from="u" to="pchip_linear_f"/>
  <line from="pchip_linear_f" to="y_pchip_linear"/>
  <line from="u" to="pchip_cubic_f"/>
  <line from="pchip_cubic_f" to="y_pchip_cubic"/>
  <line from="u" to="pchip_flat_f"/>
  <line from="pchip_flat_f" to="y_pchip_flat"/>
  <line from="u" to="makima_clip_f"/>
  <line from="makima_clip_f" to="y_makima_clip"/>
  <line from="u" to="makima_linear_f"/>
  <line from="makima_linear_f" to="y_makima_linear"/>
  <line from="u" to="makima_cubic_f"/>
  <line from="makima_cubic_f" to="y_makima_cubic"/>
  <line from="u" to="makima_flat_f"/>
  <line from="makima_flat_f" to="y_makima_flat"/>
  <line from="u" to="spline_cubic_f"/>
  <line from="spline_cubic_f" to="y_spline_cubic"/>
  <line from="u" to="clamped_clip_f"/>
  <line from="clamped_clip_f" to="y_clamped_clip"/>
  <line from="u" to="clamped_linear_f"/>
  <line from="clamped_linear_f" to="y_clamped_linear"/>
  <line from="u" to="clamped_cubic_f"/>
  <line from="clamped_cubic_f" to="y_clamped_cubic"/>
  <line from="u" to="ends_natural_cubic_f"/>
  <line from="ends_natural_cubic_f" to="y_ends_natural_cubic"/>
  <line from="u" to="periodic_clip_f"/>
  <line from="periodic_clip_f" to="y_periodic_clip"/>
  <line from="u" to="periodic_cubic_f"/>
  <line from="periodic_cubic_f" to="y_periodic_cubic"/>
  <line from="u" to="periodic3_f"/>
  <line from="periodic3_f" to="y_periodic3"/>
  <line from="u" to="linear_constant_f"/>
  <line from="linear_constant_f" to="y_linear_constant"/>
  <line from="u" to="pchip_constant_f"/>
  <line from="pchip_constant_f" to="y_pchip_constant"/>
  <line from="spline_nan_f" to="spline_nan_isnan:1"/>
  <line from="spline_nan_f" to="spline_nan_isnan:2"/>
  <line from="u" to="spline_nan_f"/>
  <line from="spline_nan_isnan" to="y_spline_nan"/>
</diagram>
