<?xml version="1.0" encoding="UTF-8"?>
<!--
  TransportDelay and VariableTransportDelay, for the golden trace test
  (delay_reference.py: the delayed sine in closed form where the delay
  is a multiple of the step, the linear interpolation of the sampled
  sine where it is not, the recurrences of the loops).  h = 1/64, s =
  a sin t with the tunable a (the batch test's sweep).  td_exact: delay
  1/4 (16 steps), ic 0.5, the default buffer of 1024 samples (the
  others keep 8 or 64).  td_frac: delay 0.1, between samples.  td_small: delay 1/128, less than
  a step: the newest sample held, one step late.  td_short: delay 1/2
  with a buffer of 8 samples, too short: the oldest sample held.  td_vec:
  [s; t] delayed by 1/8 with ic [1 -1].  td_alg: e = s - 0.5 y, y = e
  delayed by 1/4, a loop without another block to break it.  td_int:
  x' = -x(t - 1/2), x(0) = 1, ic 1 (rk4 reads the delay at its stages).
  VariableTransportDelay: vtd_sine delays s by 1/4 + sin(2 t)/8;
  vtd_clamp by t - 1 clamped to [0, 3/4] (0 until t = 1: the newest
  sample held); vtd_vec delays [s; t] by [0.1; 0.3]; vtd_alg is td_alg
  through the VariableTransportDelay's u1.
-->
<diagram name="delay">
  <solver method="rk4" step="1/64" stop="3"/>
  <param name="a" value="1"/>
  <block type="Sine" name="s" amplitude="a"/>
  <block type="Clock" name="clk"/>
  <block type="Mux" name="v"/>
  <block type="TransportDelay" name="td_exact" delay="0.25" ic="0.5"/>
  <block type="TransportDelay" name="td_frac" delay="0.1" buffer="64"/>
  <block type="TransportDelay" name="td_small" delay="1/128"/>
  <block type="TransportDelay" name="td_short" delay="0.5" buffer="8"/>
  <block type="TransportDelay" name="td_vec" delay="0.125" ic="[1 -1]"
         buffer="64"/>
  <block type="Sum" name="e" signs="+-"/>
  <block type="Gain" name="half" k="0.5"/>
  <block type="TransportDelay" name="td_alg" delay="0.25" buffer="64"/>
  <block type="Integrator" name="x" ic="1"/>
  <block type="TransportDelay" name="td_int" delay="0.5" ic="1" buffer="64"/>
  <block type="Gain" name="neg" k="-1"/>
  <block type="Sine" name="dsin" amplitude="0.125" frequency="2" bias="0.25"/>
  <block type="Ramp" name="dramp" initial="-1"/>
  <block type="Constant" name="dvec" value="[0.1 0.3]"/>
  <block type="Constant" name="dconst" value="0.25"/>
  <block type="VariableTransportDelay" name="vtd_sine" buffer="64"/>
  <block type="VariableTransportDelay" name="vtd_clamp" maxdelay="0.75" ic="2"
         buffer="64"/>
  <block type="VariableTransportDelay" name="vtd_vec" maxdelay="0.5"
         buffer="64"/>
  <block type="Sum" name="e2" signs="+-"/>
  <block type="Gain" name="half2" k="0.5"/>
  <block type="VariableTransportDelay" name="vtd_alg" buffer="64"/>
  <block type="Outport" name="td_exact_out"/>
  <block type="Outport" name="td_frac_out"/>
  <block type="Outport" name="td_small_out"/>
  <block type="Outport" name="td_short_out"/>
  <block type="Outport" name="td_vec_out"/>
  <block type="Outport" name="td_alg_out"/>
  <block type="Outport" name="x_out"/>
  <block type="Outport" name="vtd_sine_out"/>
  <block type="Outport" name="vtd_clamp_out"/>
  <block type="Outport" name="vtd_vec_out"/>
  <block type="Outport" name="vtd_alg_out"/>
  <line from="s" to="vtd_sine:1"/>
  <line from="dsin" to="vtd_sine:2"/>
  <line from="s" to="vtd_clamp:1"/>
  <line from="dramp" to="vtd_clamp:2"/>
  <line from="v" to="vtd_vec:1"/>
  <line from="dvec" to="vtd_vec:2"/>
  <line from="s" to="e2:1"/>
  <line from="half2" to="e2:2"/>
  <line from="e2" to="vtd_alg:1"/>
  <line from="dconst" to="vtd_alg:2"/>
  <line from="vtd_alg" to="half2"/>
  <line from="vtd_sine" to="vtd_sine_out"/>
  <line from="vtd_clamp" to="vtd_clamp_out"/>
  <line from="vtd_vec" to="vtd_vec_out"/>
  <line from="vtd_alg" to="vtd_alg_out"/>
  <line from="s" to="td_exact"/>
  <line from="s" to="td_frac"/>
  <line from="s" to="td_small"/>
  <line from="s" to="td_short"/>
  <line from="s" to="v:1"/>
  <line from="clk" to="v:2"/>
  <line from="v" to="td_vec"/>
  <line from="s" to="e:1"/>
  <line from="half" to="e:2"/>
  <line from="e" to="td_alg"/>
  <line from="td_alg" to="half"/>
  <line from="x" to="td_int"/>
  <line from="td_int" to="neg"/>
  <line from="neg" to="x"/>
  <line from="td_exact" to="td_exact_out"/>
  <line from="td_frac" to="td_frac_out"/>
  <line from="td_small" to="td_small_out"/>
  <line from="td_short" to="td_short_out"/>
  <line from="td_vec" to="td_vec_out"/>
  <line from="td_alg" to="td_alg_out"/>
  <line from="x" to="x_out"/>
</diagram>
