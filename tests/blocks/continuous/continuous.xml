<?xml version="1.0" encoding="UTF-8"?>
<!--
  ZeroPole and Derivative, for the golden trace test (reference.py:
  SciPy's lsim of the zero-pole-gain systems, exact for the constant
  input, and the difference quotients on the grid).  h = 1/64.  st is 1
  from t = 0, so each ZeroPole gives its step response: zp1 1/(s+1), zp2
  2(s+3)/((s+1)(s+2)), zp_bi 0.5(s+1)(s+4)/((s+2)(s+3)) (biproper: it
  feeds through), zp_gain a gain of 3 without states, zp_double a double pole
  at -0.5, zp_tun p/(s+p) with the tunable p (the batch
  test's sweep).  Derivative: of t^2 (t_k + t_(k-1) exactly), of the
  triangle tri (slopes +-2), of both as a vector, and at a sample time
  of 0.25 s; int_der integrates the held der_sq (h times the sum of the
  samples before each step).
-->
<diagram name="continuous">
  <solver method="rk4" step="1/64" stop="4"/>
  <param name="p" value="2"/>
  <block type="Step" name="st" time="0"/>
  <block type="Clock" name="clk"/>
  <block type="Polynomial" name="sq" coefs="[1 0 0]"/>
  <block type="RepeatingSequence" name="tri" time="[0 1 2]" values="[-1 1 -1]"/>
  <block type="Mux" name="v"/>
  <block type="ZeroPole" name="zp1" poles="-1"/>
  <block type="ZeroPole" name="zp2" zeros="-3" poles="[-1 -2]" gain="2"/>
  <block type="ZeroPole" name="zp_bi" zeros="[-1 -4]" poles="[-2 -3]" gain="0.5"/>
  <block type="ZeroPole" name="zp_gain" gain="3"/>
  <block type="ZeroPole" name="zp_double" zeros="[]" poles="[-0.5 -0.5]" gain="0.25"/>
  <block type="ZeroPole" name="zp_tun" poles="-p" gain="p"/>
  <block type="Derivative" name="der_sq"/>
  <block type="Derivative" name="der_tri"/>
  <block type="Derivative" name="der_vec"/>
  <block type="Derivative" name="der_slow" sample="0.25"/>
  <block type="Integrator" name="int_der"/>
  <block type="Outport" name="zp1_out"/>
  <block type="Outport" name="zp2_out"/>
  <block type="Outport" name="zp_bi_out"/>
  <block type="Outport" name="zp_gain_out"/>
  <block type="Outport" name="zp_double_out"/>
  <block type="Outport" name="zp_tun_out"/>
  <block type="Outport" name="der_sq_out"/>
  <block type="Outport" name="der_tri_out"/>
  <block type="Outport" name="der_vec_out"/>
  <block type="Outport" name="der_slow_out"/>
  <block type="Outport" name="int_der_out"/>
  <line from="clk" to="sq"/>
  <line from="sq" to="v:1"/>
  <line from="tri" to="v:2"/>
  <line from="st" to="zp1"/>
  <line from="st" to="zp2"/>
  <line from="st" to="zp_bi"/>
  <line from="st" to="zp_gain"/>
  <line from="st" to="zp_double"/>
  <line from="st" to="zp_tun"/>
  <line from="sq" to="der_sq"/>
  <line from="tri" to="der_tri"/>
  <line from="v" to="der_vec"/>
  <line from="sq" to="der_slow"/>
  <line from="der_sq" to="int_der"/>
  <line from="zp1" to="zp1_out"/>
  <line from="zp2" to="zp2_out"/>
  <line from="zp_bi" to="zp_bi_out"/>
  <line from="zp_gain" to="zp_gain_out"/>
  <line from="zp_double" to="zp_double_out"/>
  <line from="zp_tun" to="zp_tun_out"/>
  <line from="der_sq" to="der_sq_out"/>
  <line from="der_tri" to="der_tri_out"/>
  <line from="der_vec" to="der_vec_out"/>
  <line from="der_slow" to="der_slow_out"/>
  <line from="int_der" to="int_der_out"/>
</diagram>
