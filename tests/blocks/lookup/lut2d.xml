<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by make_refs.py: each method of a Lookup2D on one 6 x 5
     table, u1 a ramp and u2 a sine that both leave the table on each
     side; and a vector u1 with a scalar u2. -->
<diagram name="lut2d">
  <solver method="rk4" step="0.01" stop="7"/>
  <block type="Ramp" name="u1" slope="1" start="0" initial="-2.003"/>
  <block type="Sine" name="u2" amplitude="3" frequency="2.3" bias="2.1"/>
  <block type="Sine" name="u3" amplitude="1" frequency="0.9" bias="1"/>
  <block type="Lookup2D" name="z_flat_clip_f" bp1="[-1.0 0.0 0.7 1.5 2.5 4.0]" bp2="[0.0 1.0 1.8 3.0 4.2]"
         table="[-0.8415 -0.7436 -0.4373 0.1248 0.4044; 0.0 0.0 0.0 0.0 0.0; 0.6442 0.5627 0.323 -0.1152 -0.3372; 0.9975 0.9129 0.5751 -0.0536 -0.3473; 0.5985 0.7077 0.633 0.4479 0.4636; -0.7568 -0.1788 0.4886 1.5821 2.4215]"
         interp="flat" extrap="clip"/>
  <block type="Outport" name="z_flat_clip"/>
  <block type="Lookup2D" name="z_nearest_clip_f" bp1="[-1.0 0.0 0.7 1.5 2.5 4.0]" bp2="[0.0 1.0 1.8 3.0 4.2]"
         table="[-0.8415 -0.7436 -0.4373 0.1248 0.4044; 0.0 0.0 0.0 0.0 0.0; 0.6442 0.5627 0.323 -0.1152 -0.3372; 0.9975 0.9129 0.5751 -0.0536 -0.3473; 0.5985 0.7077 0.633 0.4479 0.4636; -0.7568 -0.1788 0.4886 1.5821 2.4215]"
         interp="nearest" extrap="clip"/>
  <block type="Outport" name="z_nearest_clip"/>
  <block type="Lookup2D" name="z_linear_clip_f" bp1="[-1.0 0.0 0.7 1.5 2.5 4.0]" bp2="[0.0 1.0 1.8 3.0 4.2]"
         table="[-0.8415 -0.7436 -0.4373 0.1248 0.4044; 0.0 0.0 0.0 0.0 0.0; 0.6442 0.5627 0.323 -0.1152 -0.3372; 0.9975 0.9129 0.5751 -0.0536 -0.3473; 0.5985 0.7077 0.633 0.4479 0.4636; -0.7568 -0.1788 0.4886 1.5821 2.4215]"
         interp="linear" extrap="clip"/>
  <block type="Outport" name="z_linear_clip"/>
  <block type="Lookup2D" name="z_linear_linear_f" bp1="[-1.0 0.0 0.7 1.5 2.5 4.0]" bp2="[0.0 1.0 1.8 3.0 4.2]"
         table="[-0.8415 -0.7436 -0.4373 0.1248 0.4044; 0.0 0.0 0.0 0.0 0.0; 0.6442 0.5627 0.323 -0.1152 -0.3372; 0.9975 0.9129 0.5751 -0.0536 -0.3473; 0.5985 0.7077 0.633 0.4479 0.4636; -0.7568 -0.1788 0.4886 1.5821 2.4215]"
         interp="linear" extrap="linear"/>
  <block type="Outport" name="z_linear_linear"/>
  <block type="Lookup2D" name="z_spline_clip_f" bp1="[-1.0 0.0 0.7 1.5 2.5 4.0]" bp2="[0.0 1.0 1.8 3.0 4.2]"
         table="[-0.8415 -0.7436 -0.4373 0.1248 0.4044; 0.0 0.0 0.0 0.0 0.0; 0.6442 0.5627 0.323 -0.1152 -0.3372; 0.9975 0.9129 0.5751 -0.0536 -0.3473; 0.5985 0.7077 0.633 0.4479 0.4636; -0.7568 -0.1788 0.4886 1.5821 2.4215]"
         interp="spline" extrap="clip"/>
  <block type="Outport" name="z_spline_clip"/>
  <block type="Lookup2D" name="z_spline_linear_f" bp1="[-1.0 0.0 0.7 1.5 2.5 4.0]" bp2="[0.0 1.0 1.8 3.0 4.2]"
         table="[-0.8415 -0.7436 -0.4373 0.1248 0.4044; 0.0 0.0 0.0 0.0 0.0; 0.6442 0.5627 0.323 -0.1152 -0.3372; 0.9975 0.9129 0.5751 -0.0536 -0.3473; 0.5985 0.7077 0.633 0.4479 0.4636; -0.7568 -0.1788 0.4886 1.5821 2.4215]"
         interp="spline" extrap="linear"/>
  <block type="Outport" name="z_spline_linear"/>
  <block type="Lookup2D" name="z_natural_clip_f" bp1="[-1.0 0.0 0.7 1.5 2.5 4.0]" bp2="[0.0 1.0 1.8 3.0 4.2]"
         table="[-0.8415 -0.7436 -0.4373 0.1248 0.4044; 0.0 0.0 0.0 0.0 0.0; 0.6442 0.5627 0.323 -0.1152 -0.3372; 0.9975 0.9129 0.5751 -0.0536 -0.3473; 0.5985 0.7077 0.633 0.4479 0.4636; -0.7568 -0.1788 0.4886 1.5821 2.4215]"
         interp="natural" extrap="clip"/>
  <block type="Outport" name="z_natural_clip"/>
  <block type="Lookup2D" name="z_natural_linear_f" bp1="[-1.0 0.0 0.7 1.5 2.5 4.0]" bp2="[0.0 1.0 1.8 3.0 4.2]"
         table="[-0.8415 -0.7436 -0.4373 0.1248 0.4044; 0.0 0.0 0.0 0.0 0.0; 0.6442 0.5627 0.323 -0.1152 -0.3372; 0.9975 0.9129 0.5751 -0.0536 -0.3473; 0.5985 0.7077 0.633 0.4479 0.4636; -0.7568 -0.1788 0.4886 1.5821 2.4215]"
         interp="natural" extrap="linear"/>
  <block type="Outport" name="z_natural_linear"/>
  <block type="Mux" name="uv"/>
  <block type="Lookup2D" name="z_vec_f" bp1="[-1.0 0.0 0.7 1.5 2.5 4.0]" bp2="[0.0 1.0 1.8 3.0 4.2]"
         table="[-0.8415 -0.7436 -0.4373 0.1248 0.4044; 0.0 0.0 0.0 0.0 0.0; 0.6442 0.5627 0.323 -0.1152 -0.3372; 0.9975 0.9129 0.5751 -0.0536 -0.3473; 0.5985 0.7077 0.633 0.4479 0.4636; -0.7568 -0.1788 0.4886 1.5821 2.4215]"
         interp="spline"/>
  <block type="Outport" name="z_vec"/>
  <line from="u1" to="z_flat_clip_f:1"/>
  <line from="u2" to="z_flat_clip_f:2"/>
  <line from="z_flat_clip_f" to="z_flat_clip"/>
  <line from="u1" to="z_nearest_clip_f:1"/>
  <line from="u2" to="z_nearest_clip_f:2"/>
  <line from="z_nearest_clip_f" to="z_nearest_clip"/>
  <line from="u1" to="z_linear_clip_f:1"/>
  <line from="u2" to="z_linear_clip_f:2"/>
  <line from="z_linear_clip_f" to="z_linear_clip"/>
  <line from="u1" to="z_linear_linear_f:1"/>
  <line from="u2" to="z_linear_linear_f:2"/>
  <line from="z_linear_linear_f" to="z_linear_linear"/>
  <line from="u1" to="z_spline_clip_f:1"/>
  <line from="u2" to="z_spline_clip_f:2"/>
  <line from="z_spline_clip_f" to="z_spline_clip"/>
  <line from="u1" to="z_spline_linear_f:1"/>
  <line from="u2" to="z_spline_linear_f:2"/>
  <line from="z_spline_linear_f" to="z_spline_linear"/>
  <line from="u1" to="z_natural_clip_f:1"/>
  <line from="u2" to="z_natural_clip_f:2"/>
  <line from="z_natural_clip_f" to="z_natural_clip"/>
  <line from="u1" to="z_natural_linear_f:1"/>
  <line from="u2" to="z_natural_linear_f:2"/>
  <line from="z_natural_linear_f" to="z_natural_linear"/>
  <line from="u1" to="uv:1"/>
  <line from="u3" to="uv:2"/>
  <line from="uv" to="z_vec_f:1"/>
  <line from="u2" to="z_vec_f:2"/>
  <line from="z_vec_f" to="z_vec"/>
</diagram>
