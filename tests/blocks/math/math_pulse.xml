<?xml version="1.0" encoding="UTF-8"?>
<!--
  PulseGenerator, for the golden trace test (reference.py, exact rational
  edges).  The step h = 0.01 and the periods, widths and delays are
  decimals, not binary fractions, so the grid times k*h only nearly meet
  the edges: p1 (period 0.3, 40 %, delay 0.1) turns on at t = 0.1 + 0.3 n
  and off at 0.22 + 0.3 n, every one a grid point, where the output must
  already have its new value.  p_default is the defaults (on [0, 1) of a
  2 s period), p_full is 100 % from a delay of 0.5, p_zero is 0 %.
  int_p1 integrates p1: the pulse holds over each step (it reads t_major,
  as Step does), so the integral is h times the sum of the samples.  The
  tunable amp is the batch test's sweep.
-->
<diagram name="math_pulse">
  <solver method="rk4" step="0.01" stop="2"/>
  <param name="amp" value="1.5"/>
  <block type="PulseGenerator" name="p1" amplitude="2" period="0.3" width="40" delay="0.1"/>
  <block type="PulseGenerator" name="p_default"/>
  <block type="PulseGenerator" name="p_full" width="100" delay="0.5" period="0.7"/>
  <block type="PulseGenerator" name="p_zero" width="0" period="0.1"/>
  <block type="PulseGenerator" name="p_tun" amplitude="amp" period="0.25" width="25" delay="0.05"/>
  <block type="Integrator" name="int_p1"/>
  <block type="Outport" name="p1_out"/>
  <block type="Outport" name="p_default_out"/>
  <block type="Outport" name="p_full_out"/>
  <block type="Outport" name="p_zero_out"/>
  <block type="Outport" name="p_tun_out"/>
  <block type="Outport" name="int_p1_out"/>
  <line from="p1" to="p1_out"/>
  <line from="p_default" to="p_default_out"/>
  <line from="p_full" to="p_full_out"/>
  <line from="p_zero" to="p_zero_out"/>
  <line from="p_tun" to="p_tun_out"/>
  <line from="p1" to="int_p1"/>
  <line from="int_p1" to="int_p1_out"/>
</diagram>
