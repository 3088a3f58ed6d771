<?xml version="1.0" encoding="UTF-8"?>
<!--
  Chirp, RepeatingSequence and SignalGenerator, for the golden trace test
  (reference.py: SciPy's chirp, NumPy's interp, and the waveforms from
  docs/blocks.md).  h = 1/64, so the grid times are exact binary
  fractions.  ch_fast sweeps 0.5 Hz to 3 Hz by t1 = 2 and on past it;
  rs_jump has a repeated time (a jump from 1 to -1 at 0.5) and a period
  of 1.5; rs_dec has times that are not binary fractions; rs_end ends on
  a jump (to -1 at t = 1, the period, where it restarts at 0: never
  shown).  The square and sawtooth waves run in Hz and in rad/s.  int_rs
  integrates rs_tun (a triangle, continuous, its kinks on the grid):
  piecewise quadratic, which rk4 integrates exactly (not rs_default,
  whose jump at t = 2 the last stage of the step before sees).  The
  tunable k is the batch test's sweep.
-->
<diagram name="sources_time">
  <solver method="rk4" step="1/64" stop="4"/>
  <param name="k" value="0.75"/>
  <block type="Chirp" name="ch_default"/>
  <block type="Chirp" name="ch_fast" f0="0.5" t1="2" f1="3"/>
  <block type="Chirp" name="ch_down" f0="2" t1="4" f1="0.25"/>
  <block type="RepeatingSequence" name="rs_default"/>
  <block type="RepeatingSequence" name="rs_jump" time="[0 0.5 0.5 1.5]" values="[1 1 -1 -1]"/>
  <block type="RepeatingSequence" name="rs_dec" time="[0 0.3 1]" values="[2 -1 0.5]"/>
  <block type="RepeatingSequence" name="rs_end" time="[0 1 1]" values="[0 2 -1]"/>
  <block type="RepeatingSequence" name="rs_tun" time="[0 1 2]" values="[0 k 0]"/>
  <block type="SignalGenerator" name="sg_default"/>
  <block type="SignalGenerator" name="sg_sine_hz" amplitude="2" frequency="0.75" units="Hz"/>
  <block type="SignalGenerator" name="sg_square_hz" waveform="square" frequency="1.25" units="Hz"/>
  <block type="SignalGenerator" name="sg_saw_hz" waveform="sawtooth" amplitude="3" frequency="0.5" units="Hz"/>
  <block type="SignalGenerator" name="sg_square" waveform="square" amplitude="0.5" frequency="3"/>
  <block type="SignalGenerator" name="sg_saw" waveform="sawtooth" frequency="5"/>
  <block type="SignalGenerator" name="sg_tun" waveform="sawtooth" amplitude="k" frequency="1" units="Hz"/>
  <block type="Integrator" name="int_rs"/>
  <block type="Outport" name="ch_default_out"/>
  <block type="Outport" name="ch_fast_out"/>
  <block type="Outport" name="ch_down_out"/>
  <block type="Outport" name="rs_default_out"/>
  <block type="Outport" name="rs_jump_out"/>
  <block type="Outport" name="rs_dec_out"/>
  <block type="Outport" name="rs_end_out"/>
  <block type="Outport" name="rs_tun_out"/>
  <block type="Outport" name="sg_default_out"/>
  <block type="Outport" name="sg_sine_hz_out"/>
  <block type="Outport" name="sg_square_hz_out"/>
  <block type="Outport" name="sg_saw_hz_out"/>
  <block type="Outport" name="sg_square_out"/>
  <block type="Outport" name="sg_saw_out"/>
  <block type="Outport" name="sg_tun_out"/>
  <block type="Outport" name="int_rs_out"/>
  <line from="ch_default" to="ch_default_out"/>
  <line from="ch_fast" to="ch_fast_out"/>
  <line from="ch_down" to="ch_down_out"/>
  <line from="rs_default" to="rs_default_out"/>
  <line from="rs_jump" to="rs_jump_out"/>
  <line from="rs_dec" to="rs_dec_out"/>
  <line from="rs_end" to="rs_end_out"/>
  <line from="rs_tun" to="rs_tun_out"/>
  <line from="sg_default" to="sg_default_out"/>
  <line from="sg_sine_hz" to="sg_sine_hz_out"/>
  <line from="sg_square_hz" to="sg_square_hz_out"/>
  <line from="sg_saw_hz" to="sg_saw_hz_out"/>
  <line from="sg_square" to="sg_square_out"/>
  <line from="sg_saw" to="sg_saw_out"/>
  <line from="sg_tun" to="sg_tun_out"/>
  <line from="rs_tun" to="int_rs"/>
  <line from="int_rs" to="int_rs_out"/>
</diagram>
