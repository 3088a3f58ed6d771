<?xml version="1.0" encoding="UTF-8"?>
<!--
  The math blocks of blocks_math.c, for the golden trace test
  (reference.py): Bias, UnaryMinus, Reciprocal, Polynomial, DotProduct,
  SumOfElements, ProductOfElements, Rounding, DegreesToRadians and
  RadiansToDegrees (one product each by the double nearest pi/180 or
  180/pi, as NumPy's np.pi / 180 rounds it).  Their inputs are
  x = t - 2 and z = 1 - 0.75 t on the grid of h = 1/64, so that x meets
  0 (t = 2: 1/0 = inf, and 1/inf = 0 in recip2_x) and the halves
  -1.5, -0.5, 0.5, 1.5 (round's ties, away from zero) on the grid.  The
  tunable k is the batch test's sweep.
-->
<diagram name="math_ops">
  <solver method="rk4" step="1/64" stop="4"/>
  <param name="k" value="0.75"/>
  <block type="Ramp" name="x" slope="1" start="0" initial="-2"/>
  <block type="Ramp" name="z" slope="-0.75" start="0" initial="1"/>
  <block type="Constant" name="c" value="0.5"/>
  <block type="Constant" name="m2" value="-2"/>
  <block type="Concatenate" name="xz" inputs="2"/>
  <block type="Concatenate" name="zc" inputs="2"/>
  <block type="Concatenate" name="xzc" inputs="3"/>
  <block type="Bias" name="bias_x" bias="k"/>
  <block type="Bias" name="bias_widen" bias="[1 -2]"/>
  <block type="Bias" name="bias_xz" bias="[0.25 -0.5]"/>
  <block type="UnaryMinus" name="neg_x"/>
  <block type="UnaryMinus" name="neg_xz"/>
  <block type="UnaryMinus" name="neg_m2"/>
  <block type="Reciprocal" name="recip_z"/>
  <block type="Reciprocal" name="recip_zc"/>
  <block type="Reciprocal" name="recip_x"/>
  <block type="Reciprocal" name="recip2_x"/>
  <block type="Polynomial" name="poly_x" coefs="[2 -3 0.5 1]"/>
  <block type="Polynomial" name="poly_k" coefs="[k -1 0.25]"/>
  <block type="Polynomial" name="poly_one" coefs="3"/>
  <block type="Polynomial" name="poly_lin" coefs="[0.5 1]"/>
  <block type="DotProduct" name="dot_vec"/>
  <block type="DotProduct" name="dot_scalar"/>
  <block type="SumOfElements" name="sum_xzc"/>
  <block type="SumOfElements" name="sum_x"/>
  <block type="ProductOfElements" name="prod_xzc"/>
  <block type="ProductOfElements" name="prod_x"/>
  <block type="Rounding" name="floor_x" function="floor"/>
  <block type="Rounding" name="ceil_x" function="ceil"/>
  <block type="Rounding" name="round_x" function="round"/>
  <block type="Rounding" name="fix_x" function="fix"/>
  <block type="Rounding" name="round_xz" function="round"/>
  <block type="Rounding" name="floor_default"/>
  <!-- A state, which the batch target needs (see CMakeLists.txt). -->
  <block type="Integrator" name="integral"/>
  <block type="Outport" name="bias_x_out"/>
  <block type="Outport" name="bias_widen_out"/>
  <block type="Outport" name="bias_xz_out"/>
  <block type="Outport" name="neg_x_out"/>
  <block type="Outport" name="neg_xz_out"/>
  <block type="Outport" name="neg_m2_out"/>
  <block type="Outport" name="recip_z_out"/>
  <block type="Outport" name="recip_zc_out"/>
  <block type="Outport" name="recip2_x_out"/>
  <block type="Outport" name="poly_x_out"/>
  <block type="Outport" name="poly_k_out"/>
  <block type="Outport" name="poly_one_out"/>
  <block type="Outport" name="poly_lin_out"/>
  <block type="Outport" name="dot_vec_out"/>
  <block type="Outport" name="dot_scalar_out"/>
  <block type="Outport" name="sum_xzc_out"/>
  <block type="Outport" name="sum_x_out"/>
  <block type="Outport" name="prod_xzc_out"/>
  <block type="Outport" name="prod_x_out"/>
  <block type="Outport" name="floor_x_out"/>
  <block type="Outport" name="ceil_x_out"/>
  <block type="Outport" name="round_x_out"/>
  <block type="Outport" name="fix_x_out"/>
  <block type="Outport" name="round_xz_out"/>
  <block type="Outport" name="floor_default_out"/>
  <block type="DegreesToRadians" name="d2r_x"/>
  <block type="RadiansToDegrees" name="r2d_xz"/>
  <block type="Outport" name="d2r_x_out"/>
  <block type="Outport" name="r2d_xz_out"/>
  <block type="Outport" name="int_z"/>
  <line from="x" to="xz:1"/>
  <line from="z" to="xz:2"/>
  <line from="z" to="zc:1"/>
  <line from="c" to="zc:2"/>
  <line from="x" to="xzc:1"/>
  <line from="z" to="xzc:2"/>
  <line from="c" to="xzc:3"/>
  <line from="x" to="bias_x"/>
  <line from="x" to="bias_widen"/>
  <line from="xz" to="bias_xz"/>
  <line from="x" to="neg_x"/>
  <line from="xz" to="neg_xz"/>
  <line from="m2" to="neg_m2"/>
  <line from="z" to="recip_z"/>
  <line from="zc" to="recip_zc"/>
  <line from="x" to="recip_x"/>
  <line from="recip_x" to="recip2_x"/>
  <line from="x" to="poly_x"/>
  <line from="xz" to="poly_k"/>
  <line from="x" to="poly_one"/>
  <line from="z" to="poly_lin"/>
  <line from="xz" to="dot_vec:1"/>
  <line from="zc" to="dot_vec:2"/>
  <line from="x" to="dot_scalar:1"/>
  <line from="z" to="dot_scalar:2"/>
  <line from="xzc" to="sum_xzc"/>
  <line from="x" to="sum_x"/>
  <line from="xzc" to="prod_xzc"/>
  <line from="x" to="prod_x"/>
  <line from="x" to="floor_x"/>
  <line from="x" to="ceil_x"/>
  <line from="x" to="round_x"/>
  <line from="x" to="fix_x"/>
  <line from="xz" to="round_xz"/>
  <line from="z" to="floor_default"/>
  <line from="bias_x" to="bias_x_out"/>
  <line from="bias_widen" to="bias_widen_out"/>
  <line from="bias_xz" to="bias_xz_out"/>
  <line from="neg_x" to="neg_x_out"/>
  <line from="neg_xz" to="neg_xz_out"/>
  <line from="neg_m2" to="neg_m2_out"/>
  <line from="recip_z" to="recip_z_out"/>
  <line from="recip_zc" to="recip_zc_out"/>
  <line from="recip2_x" to="recip2_x_out"/>
  <line from="poly_x" to="poly_x_out"/>
  <line from="poly_k" to="poly_k_out"/>
  <line from="poly_one" to="poly_one_out"/>
  <line from="poly_lin" to="poly_lin_out"/>
  <line from="dot_vec" to="dot_vec_out"/>
  <line from="dot_scalar" to="dot_scalar_out"/>
  <line from="sum_xzc" to="sum_xzc_out"/>
  <line from="sum_x" to="sum_x_out"/>
  <line from="prod_xzc" to="prod_xzc_out"/>
  <line from="prod_x" to="prod_x_out"/>
  <line from="floor_x" to="floor_x_out"/>
  <line from="ceil_x" to="ceil_x_out"/>
  <line from="round_x" to="round_x_out"/>
  <line from="fix_x" to="fix_x_out"/>
  <line from="round_xz" to="round_xz_out"/>
  <line from="floor_default" to="floor_default_out"/>
  <line from="z" to="integral"/>
  <line from="integral" to="int_z"/>
  <line from="x" to="d2r_x"/>
  <line from="xz" to="r2d_xz"/>
  <line from="d2r_x" to="d2r_x_out"/>
  <line from="r2d_xz" to="r2d_xz_out"/>
</diagram>
