<?xml version="1.0" encoding="UTF-8"?>
<!--
  MultiportSwitch, for the golden trace test (reference.py).  The control
  ctl = t - 0.5 runs from -0.5 to 3.5 on the grid of h = 1/64, meeting the
  integers 1, 2, 3 (t = 1.5, 2.5, 3.5) exactly: truncated toward zero and
  clamped to 1 .. 3, it selects x = t - 2, z = 1 - 0.75 t and the tunable
  constant k.  mps_nan's control 2 sqrt(t - 2) is NaN for t < 2 (selects
  input 1) and reaches 2 at t = 3 exactly.  The tunable k is the batch
  test's sweep.
-->
<diagram name="math_route">
  <solver method="rk4" step="1/64" stop="4"/>
  <param name="k" value="0.75"/>
  <block type="Ramp" name="ctl" slope="1" start="0" initial="-0.5"/>
  <block type="Ramp" name="x" slope="1" start="0" initial="-2"/>
  <block type="Ramp" name="z" slope="-0.75" start="0" initial="1"/>
  <block type="Constant" name="kc" value="k"/>
  <block type="Constant" name="v" value="[10 20]"/>
  <block type="Concatenate" name="xz" inputs="2"/>
  <block type="Sqrt" name="sq"/>
  <block type="Gain" name="sq2" k="2"/>
  <block type="MultiportSwitch" name="mps3" inputs="3"/>
  <block type="MultiportSwitch" name="mps_vec"/>
  <block type="MultiportSwitch" name="mps_one" inputs="1"/>
  <block type="MultiportSwitch" name="mps_nan"/>
  <block type="MultiportSwitch" name="mps_widen" inputs="3"/>
  <!-- A state, which the batch target needs (see CMakeLists.txt). -->
  <block type="Integrator" name="integral"/>
  <block type="Outport" name="mps3_out"/>
  <block type="Outport" name="mps_vec_out"/>
  <block type="Outport" name="mps_one_out"/>
  <block type="Outport" name="mps_nan_out"/>
  <block type="Outport" name="mps_widen_out"/>
  <block type="Outport" name="int_z"/>
  <line from="x" to="xz:1"/>
  <line from="z" to="xz:2"/>
  <line from="x" to="sq"/>
  <line from="sq" to="sq2"/>
  <line from="ctl" to="mps3:1"/>
  <line from="x" to="mps3:2"/>
  <line from="z" to="mps3:3"/>
  <line from="kc" to="mps3:4"/>
  <line from="ctl" to="mps_vec:1"/>
  <line from="xz" to="mps_vec:2"/>
  <line from="v" to="mps_vec:3"/>
  <line from="ctl" to="mps_one:1"/>
  <line from="z" to="mps_one:2"/>
  <line from="sq2" to="mps_nan:1"/>
  <line from="x" to="mps_nan:2"/>
  <line from="z" to="mps_nan:3"/>
  <line from="ctl" to="mps_widen:1"/>
  <line from="kc" to="mps_widen:2"/>
  <line from="xz" to="mps_widen:3"/>
  <line from="v" to="mps_widen:4"/>
  <line from="mps3" to="mps3_out"/>
  <line from="mps_vec" to="mps_vec_out"/>
  <line from="mps_one" to="mps_one_out"/>
  <line from="mps_nan" to="mps_nan_out"/>
  <line from="mps_widen" to="mps_widen_out"/>
  <line from="z" to="integral"/>
  <line from="integral" to="int_z"/>
</diagram>
