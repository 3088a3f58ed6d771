<?xml version="1.0" encoding="UTF-8"?>
<!--
  The comparison blocks of blocks_math.c, for the golden trace test
  (reference.py): CompareToConstant, CompareToZero, IntervalTest and
  WrapToZero.  Their inputs are x = t - 2 and z = 1 - 0.75 t on the grid
  of h = 1/64, exact binary fractions, so the edges are met on purpose:
  x = 0 (t = 2) for CompareToZero, x = 0.5 = thr (t = 2.5) and
  2x = 3 (t = 3.5) for the constants, x = -0.5 and 1 (t = 1.5, 3) at the
  interval's ends, x = 0.25 at the one-point interval, x = 1 at the wrap
  threshold (not above it: passes).  sq = sqrt(x) is NaN for t < 2: the
  NaN cases (wz_nan is 1 where WrapToZero's output is not NaN).  The
  tunable thr is the batch test's sweep.
-->
<diagram name="math_compare">
  <solver method="rk4" step="1/64" stop="4"/>
  <param name="thr" value="0.5"/>
  <block type="Ramp" name="x" slope="1" start="0" initial="-2"/>
  <block type="Ramp" name="z" slope="-0.75" start="0" initial="1"/>
  <block type="Gain" name="x2" k="2"/>
  <block type="Sqrt" name="sq"/>
  <block type="Concatenate" name="xz" inputs="2"/>
  <block type="CompareToConstant" name="cc_eq" operator="==" constant="thr"/>
  <block type="CompareToConstant" name="cc_ne" operator="~=" constant="thr"/>
  <block type="CompareToConstant" name="cc_lt" operator="&lt;" constant="thr"/>
  <block type="CompareToConstant" name="cc_le" operator="&lt;=" constant="thr"/>
  <block type="CompareToConstant" name="cc_gt" operator=">" constant="thr"/>
  <block type="CompareToConstant" name="cc_ge" operator=">=" constant="thr"/>
  <block type="CompareToConstant" name="cc_vec" operator=">=" constant="[0 -0.5]"/>
  <block type="CompareToConstant" name="cc_widen" operator="&lt;" constant="[-1 0 1]"/>
  <block type="CompareToConstant" name="cc_default"/>
  <block type="CompareToConstant" name="cc_nan" operator="&lt;" constant="1"/>
  <block type="CompareToZero" name="cz_eq" operator="=="/>
  <block type="CompareToZero" name="cz_ne" operator="~="/>
  <block type="CompareToZero" name="cz_lt" operator="&lt;"/>
  <block type="CompareToZero" name="cz_le"/>
  <block type="CompareToZero" name="cz_gt" operator=">"/>
  <block type="CompareToZero" name="cz_ge" operator=">="/>
  <block type="CompareToZero" name="cz_vec" operator=">"/>
  <block type="CompareToZero" name="cz_nan_ne" operator="~="/>
  <block type="CompareToZero" name="cz_nan_ge" operator=">="/>
  <block type="IntervalTest" name="it_cc" lower="-0.5" upper="1"/>
  <block type="IntervalTest" name="it_oo" lower="-0.5" upper="1" lowerend="open" upperend="open"/>
  <block type="IntervalTest" name="it_co" lower="-0.5" upper="1" upperend="open"/>
  <block type="IntervalTest" name="it_oc" lower="-0.5" upper="1" lowerend="open"/>
  <block type="IntervalTest" name="it_vec" lower="[-1 -0.5]" upper="[0.5 0]"/>
  <block type="IntervalTest" name="it_point" lower="0.25" upper="0.25"/>
  <block type="IntervalTest" name="it_default"/>
  <block type="IntervalTest" name="it_nan"/>
  <block type="IntervalTest" name="it_tun" lower="-thr" upper="thr" upperend="open"/>
  <block type="WrapToZero" name="wz" threshold="1"/>
  <block type="WrapToZero" name="wz_vec" threshold="[0 0.5]"/>
  <block type="WrapToZero" name="wz_default"/>
  <block type="WrapToZero" name="wz_tun" threshold="thr"/>
  <block type="WrapToZero" name="wz_sq" threshold="1"/>
  <block type="RelationalOperator" name="wz_nan" operator="=="/>
  <!-- A state, which the batch target needs (see CMakeLists.txt). -->
  <block type="Integrator" name="integral"/>
  <block type="Outport" name="cc_eq_out"/>
  <block type="Outport" name="cc_ne_out"/>
  <block type="Outport" name="cc_lt_out"/>
  <block type="Outport" name="cc_le_out"/>
  <block type="Outport" name="cc_gt_out"/>
  <block type="Outport" name="cc_ge_out"/>
  <block type="Outport" name="cc_vec_out"/>
  <block type="Outport" name="cc_widen_out"/>
  <block type="Outport" name="cc_default_out"/>
  <block type="Outport" name="cc_nan_out"/>
  <block type="Outport" name="cz_eq_out"/>
  <block type="Outport" name="cz_ne_out"/>
  <block type="Outport" name="cz_lt_out"/>
  <block type="Outport" name="cz_le_out"/>
  <block type="Outport" name="cz_gt_out"/>
  <block type="Outport" name="cz_ge_out"/>
  <block type="Outport" name="cz_vec_out"/>
  <block type="Outport" name="cz_nan_ne_out"/>
  <block type="Outport" name="cz_nan_ge_out"/>
  <block type="Outport" name="it_cc_out"/>
  <block type="Outport" name="it_oo_out"/>
  <block type="Outport" name="it_co_out"/>
  <block type="Outport" name="it_oc_out"/>
  <block type="Outport" name="it_vec_out"/>
  <block type="Outport" name="it_point_out"/>
  <block type="Outport" name="it_default_out"/>
  <block type="Outport" name="it_nan_out"/>
  <block type="Outport" name="it_tun_out"/>
  <block type="Outport" name="wz_out"/>
  <block type="Outport" name="wz_vec_out"/>
  <block type="Outport" name="wz_default_out"/>
  <block type="Outport" name="wz_tun_out"/>
  <block type="Outport" name="wz_nan_out"/>
  <block type="Outport" name="int_z"/>
  <line from="x" to="xz:1"/>
  <line from="z" to="xz:2"/>
  <line from="x" to="x2"/>
  <line from="x" to="sq"/>
  <line from="x" to="cc_eq"/>
  <line from="x" to="cc_ne"/>
  <line from="x" to="cc_lt"/>
  <line from="x" to="cc_le"/>
  <line from="x" to="cc_gt"/>
  <line from="x" to="cc_ge"/>
  <line from="xz" to="cc_vec"/>
  <line from="x" to="cc_widen"/>
  <line from="x2" to="cc_default"/>
  <line from="sq" to="cc_nan"/>
  <line from="x" to="cz_eq"/>
  <line from="x" to="cz_ne"/>
  <line from="x" to="cz_lt"/>
  <line from="x" to="cz_le"/>
  <line from="x" to="cz_gt"/>
  <line from="x" to="cz_ge"/>
  <line from="xz" to="cz_vec"/>
  <line from="sq" to="cz_nan_ne"/>
  <line from="sq" to="cz_nan_ge"/>
  <line from="x" to="it_cc"/>
  <line from="x" to="it_oo"/>
  <line from="x" to="it_co"/>
  <line from="x" to="it_oc"/>
  <line from="xz" to="it_vec"/>
  <line from="x" to="it_point"/>
  <line from="x" to="it_default"/>
  <line from="sq" to="it_nan"/>
  <line from="x" to="it_tun"/>
  <line from="x" to="wz"/>
  <line from="xz" to="wz_vec"/>
  <line from="x" to="wz_default"/>
  <line from="z" to="wz_tun"/>
  <line from="sq" to="wz_sq"/>
  <line from="wz_sq" to="wz_nan:1"/>
  <line from="wz_sq" to="wz_nan:2"/>
  <line from="cc_eq" to="cc_eq_out"/>
  <line from="cc_ne" to="cc_ne_out"/>
  <line from="cc_lt" to="cc_lt_out"/>
  <line from="cc_le" to="cc_le_out"/>
  <line from="cc_gt" to="cc_gt_out"/>
  <line from="cc_ge" to="cc_ge_out"/>
  <line from="cc_vec" to="cc_vec_out"/>
  <line from="cc_widen" to="cc_widen_out"/>
  <line from="cc_default" to="cc_default_out"/>
  <line from="cc_nan" to="cc_nan_out"/>
  <line from="cz_eq" to="cz_eq_out"/>
  <line from="cz_ne" to="cz_ne_out"/>
  <line from="cz_lt" to="cz_lt_out"/>
  <line from="cz_le" to="cz_le_out"/>
  <line from="cz_gt" to="cz_gt_out"/>
  <line from="cz_ge" to="cz_ge_out"/>
  <line from="cz_vec" to="cz_vec_out"/>
  <line from="cz_nan_ne" to="cz_nan_ne_out"/>
  <line from="cz_nan_ge" to="cz_nan_ge_out"/>
  <line from="it_cc" to="it_cc_out"/>
  <line from="it_oo" to="it_oo_out"/>
  <line from="it_co" to="it_co_out"/>
  <line from="it_oc" to="it_oc_out"/>
  <line from="it_vec" to="it_vec_out"/>
  <line from="it_point" to="it_point_out"/>
  <line from="it_default" to="it_default_out"/>
  <line from="it_nan" to="it_nan_out"/>
  <line from="it_tun" to="it_tun_out"/>
  <line from="wz" to="wz_out"/>
  <line from="wz_vec" to="wz_vec_out"/>
  <line from="wz_default" to="wz_default_out"/>
  <line from="wz_tun" to="wz_tun_out"/>
  <line from="wz_nan" to="wz_nan_out"/>
  <line from="z" to="integral"/>
  <line from="integral" to="int_z"/>
</diagram>
