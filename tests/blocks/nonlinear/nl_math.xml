<?xml version="1.0" encoding="UTF-8"?>
<!--
  The smooth nonlinear blocks over their domains, for the golden trace
  test (reference.py): Abs, Sign, Sqrt, Math, Trigonometric and Fcn,
  driven by x = t - 2 (exact on the grid of h = 1/128, so x meets -1, 0
  and 1 exactly), h = x/2 (in [-1, 1], asin's and acos's whole domain)
  and s = 1.5 + sin(3t) (in [0.5, 2.5], for log and the like).  The
  values outside a domain (NaN, inf) are turned into finite columns by
  the blocks after them: sqrt_ok and asin_nan compare a NaN with itself,
  atan_recip is atan(1/x) (pi/2 at x = 0), exp_log is exp(log|x|) (0 at
  x = 0), not_nan is NOT of a NaN, min_nan the min of a NaN and 1.  The
  tunable k (in the Fcn) is the batch test's sweep.
-->
<diagram name="nl_math">
  <solver method="rk4" step="1/128" stop="4"/>
  <param name="k" value="0.75"/>
  <block type="Ramp" name="x" slope="1" start="0" initial="-2"/>
  <block type="Sine" name="s" amplitude="1" frequency="3" bias="1.5"/>
  <block type="Sine" name="sn" amplitude="1" frequency="3"/>
  <block type="Gain" name="h" k="0.5"/>
  <block type="Constant" name="one" value="1"/>

  <block type="Abs" name="abs"/>
  <block type="Sign" name="sign"/>
  <block type="Sqrt" name="sqrt"/>
  <block type="Sqrt" name="sqrt_abs"/>
  <block type="RelationalOperator" name="sqrt_cmp" operator="=="/>
  <block type="Sign" name="sign_sqrt"/>
  <block type="RelationalOperator" name="sign_cmp" operator="~="/>
  <block type="Logic" name="not_sqrt" operator="NOT" inputs="1"/>
  <block type="MinMax" name="min_sqrt" function="min" inputs="2"/>

  <block type="Math" name="exp" function="exp"/>
  <block type="Math" name="log" function="log"/>
  <block type="Math" name="log10" function="log10"/>
  <block type="Math" name="pow" function="pow"/>
  <block type="Math" name="square" function="square"/>
  <block type="Math" name="recip" function="reciprocal"/>
  <block type="Math" name="hypot" function="hypot"/>
  <block type="Math" name="log_abs" function="log"/>
  <block type="Math" name="exp_log_abs" function="exp"/>
  <block type="Math" name="recip_x" function="reciprocal"/>
  <block type="Trigonometric" name="atan_recip_x" function="atan"/>

  <block type="Trigonometric" name="sin" function="sin"/>
  <block type="Trigonometric" name="cos" function="cos"/>
  <block type="Trigonometric" name="tan" function="tan"/>
  <block type="Trigonometric" name="asin" function="asin"/>
  <block type="Trigonometric" name="acos" function="acos"/>
  <block type="Trigonometric" name="atan" function="atan"/>
  <block type="Trigonometric" name="atan2" function="atan2"/>
  <block type="Trigonometric" name="atan2_0" function="atan2"/>
  <block type="Trigonometric" name="sinh" function="sinh"/>
  <block type="Trigonometric" name="cosh" function="cosh"/>
  <block type="Trigonometric" name="tanh" function="tanh"/>
  <block type="Trigonometric" name="asin_x" function="asin"/>
  <block type="RelationalOperator" name="asin_cmp" operator="~="/>

  <block type="Concatenate" name="xsh" inputs="3"/>
  <block type="Fcn" name="fcn" expr="k*u[1]^2 - sin(u(2)) + abs(u[3])/(1 + u[1]*u[1]) + min(u[2], 2) + atan2(u[1], k)"/>
  <block type="Fcn" name="fcn_u" expr="exp(-u)*cos(2*pi*u) + 3"/>

  <!-- A state, which the batch target needs (see CMakeLists.txt). -->
  <block type="Integrator" name="integral"/>
  <block type="Outport" name="abs_x"/>
  <block type="Outport" name="sign_x"/>
  <block type="Outport" name="sqrt_abs_x"/>
  <block type="Outport" name="sqrt_ok"/>
  <block type="Outport" name="sign_nan"/>
  <block type="Outport" name="not_nan"/>
  <block type="Outport" name="min_nan"/>
  <block type="Outport" name="exp_x"/>
  <block type="Outport" name="log_s"/>
  <block type="Outport" name="log10_s"/>
  <block type="Outport" name="pow_sx"/>
  <block type="Outport" name="square_x"/>
  <block type="Outport" name="recip_s"/>
  <block type="Outport" name="hypot_xs"/>
  <block type="Outport" name="exp_log"/>
  <block type="Outport" name="atan_recip"/>
  <block type="Outport" name="sin_x"/>
  <block type="Outport" name="cos_x"/>
  <block type="Outport" name="tan_x"/>
  <block type="Outport" name="asin_h"/>
  <block type="Outport" name="acos_h"/>
  <block type="Outport" name="atan_x"/>
  <block type="Outport" name="atan2_snx"/>
  <block type="Outport" name="atan2_zero"/>
  <block type="Outport" name="sinh_x"/>
  <block type="Outport" name="cosh_x"/>
  <block type="Outport" name="tanh_x"/>
  <block type="Outport" name="asin_nan"/>
  <block type="Outport" name="fcn_vec"/>
  <block type="Outport" name="fcn_scalar"/>

  <block type="Outport" name="int_x"/>
  <line from="x" to="h"/>
  <line from="x" to="abs"/>
  <line from="x" to="sign"/>
  <line from="x" to="sqrt"/>
  <line from="abs" to="sqrt_abs"/>
  <line from="sqrt" to="sqrt_cmp:1"/>
  <line from="sqrt" to="sqrt_cmp:2"/>
  <line from="sqrt" to="sign_sqrt"/>
  <line from="sign_sqrt" to="sign_cmp:1"/>
  <line from="sign_sqrt" to="sign_cmp:2"/>
  <line from="sqrt" to="not_sqrt"/>
  <line from="sqrt" to="min_sqrt:1"/>
  <line from="one" to="min_sqrt:2"/>

  <line from="x" to="exp"/>
  <line from="s" to="log"/>
  <line from="s" to="log10"/>
  <line from="s" to="pow:1"/>
  <line from="x" to="pow:2"/>
  <line from="x" to="square"/>
  <line from="s" to="recip"/>
  <line from="x" to="hypot:1"/>
  <line from="s" to="hypot:2"/>
  <line from="abs" to="log_abs"/>
  <line from="log_abs" to="exp_log_abs"/>
  <line from="x" to="recip_x"/>
  <line from="recip_x" to="atan_recip_x"/>

  <line from="x" to="sin"/>
  <line from="x" to="cos"/>
  <line from="x" to="tan"/>
  <line from="h" to="asin"/>
  <line from="h" to="acos"/>
  <line from="x" to="atan"/>
  <line from="sn" to="atan2:1"/>
  <line from="x" to="atan2:2"/>
  <line from="x" to="atan2_0:1"/>
  <line from="abs" to="atan2_0:2"/>
  <line from="x" to="sinh"/>
  <line from="x" to="cosh"/>
  <line from="x" to="tanh"/>
  <line from="x" to="asin_x"/>
  <line from="asin_x" to="asin_cmp:1"/>
  <line from="asin_x" to="asin_cmp:2"/>

  <line from="x" to="xsh:1"/>
  <line from="s" to="xsh:2"/>
  <line from="h" to="xsh:3"/>
  <line from="xsh" to="fcn"/>
  <line from="h" to="fcn_u"/>

  <line from="abs" to="abs_x"/>
  <line from="sign" to="sign_x"/>
  <line from="sqrt_abs" to="sqrt_abs_x"/>
  <line from="sqrt_cmp" to="sqrt_ok"/>
  <line from="sign_cmp" to="sign_nan"/>
  <line from="not_sqrt" to="not_nan"/>
  <line from="min_sqrt" to="min_nan"/>
  <line from="exp" to="exp_x"/>
  <line from="log" to="log_s"/>
  <line from="log10" to="log10_s"/>
  <line from="pow" to="pow_sx"/>
  <line from="square" to="square_x"/>
  <line from="recip" to="recip_s"/>
  <line from="hypot" to="hypot_xs"/>
  <line from="exp_log_abs" to="exp_log"/>
  <line from="atan_recip_x" to="atan_recip"/>
  <line from="sin" to="sin_x"/>
  <line from="cos" to="cos_x"/>
  <line from="tan" to="tan_x"/>
  <line from="asin" to="asin_h"/>
  <line from="acos" to="acos_h"/>
  <line from="atan" to="atan_x"/>
  <line from="atan2" to="atan2_snx"/>
  <line from="atan2_0" to="atan2_zero"/>
  <line from="sinh" to="sinh_x"/>
  <line from="cosh" to="cosh_x"/>
  <line from="tanh" to="tanh_x"/>
  <line from="asin_cmp" to="asin_nan"/>
  <line from="fcn" to="fcn_vec"/>
  <line from="fcn_u" to="fcn_scalar"/>
  <line from="x" to="integral"/>
  <line from="integral" to="int_x"/>
</diagram>
