<?xml version="1.0" encoding="UTF-8"?>
<!--
  Counter, DigitalClock, RandomNumber, UniformRandomNumber and
  BandLimitedWhiteNoise, for the
  golden trace test (reference.py, which counts the hits and repeats
  brt_random.h's generator in Python integers).  h = 1/64; the sample
  times are whole numbers of steps, some with offsets, before whose first
  hit the outputs are what the initial memory gives (a count of 0, the
  first draw; the DigitalClock's t = 0).  int_cnt integrates the held
  count: h times the sum of the samples before each step.  The tunable m is the batch
  test's sweep (rn_tun's mean, ru_tun's minimum).
-->
<diagram name="sources_discrete">
  <solver method="rk4" step="1/64" stop="4"/>
  <param name="m" value="0.5"/>
  <block type="Counter" name="cnt" sample="1/16"/>
  <block type="Counter" name="cnt_off" limit="2" sample="[0.125 0.03125]"/>
  <block type="Counter" name="cnt_zero" limit="0" sample="0.25"/>
  <block type="DigitalClock" name="dclk" sample="0.25"/>
  <block type="DigitalClock" name="dclk_off" sample="[0.5 0.125]"/>
  <block type="RandomNumber" name="rn" sample="1/16"/>
  <block type="RandomNumber" name="rn2" mean="1" variance="4" seed="42" sample="0.125"/>
  <block type="RandomNumber" name="rn_tun" mean="m" variance="0.25" seed="4294967295" sample="1/64"/>
  <block type="UniformRandomNumber" name="ru" sample="1/16"/>
  <block type="UniformRandomNumber" name="ru2" minimum="2" maximum="5" seed="99" sample="[0.125 0.0625]"/>
  <block type="UniformRandomNumber" name="ru_tun" minimum="m" maximum="2" seed="1" sample="1/32"/>
  <block type="BandLimitedWhiteNoise" name="bw" sample="1/16"/>
  <block type="BandLimitedWhiteNoise" name="bw2" power="0.02" seed="7" sample="[0.25 0.0625]"/>
  <block type="Integrator" name="int_cnt"/>
  <block type="Outport" name="cnt_out"/>
  <block type="Outport" name="cnt_off_out"/>
  <block type="Outport" name="cnt_zero_out"/>
  <block type="Outport" name="dclk_out"/>
  <block type="Outport" name="dclk_off_out"/>
  <block type="Outport" name="rn_out"/>
  <block type="Outport" name="rn2_out"/>
  <block type="Outport" name="rn_tun_out"/>
  <block type="Outport" name="ru_out"/>
  <block type="Outport" name="ru2_out"/>
  <block type="Outport" name="ru_tun_out"/>
  <block type="Outport" name="bw_out"/>
  <block type="Outport" name="bw2_out"/>
  <block type="Outport" name="int_cnt_out"/>
  <line from="cnt" to="cnt_out"/>
  <line from="cnt_off" to="cnt_off_out"/>
  <line from="cnt_zero" to="cnt_zero_out"/>
  <line from="dclk" to="dclk_out"/>
  <line from="dclk_off" to="dclk_off_out"/>
  <line from="rn" to="rn_out"/>
  <line from="rn2" to="rn2_out"/>
  <line from="rn_tun" to="rn_tun_out"/>
  <line from="ru" to="ru_out"/>
  <line from="ru2" to="ru2_out"/>
  <line from="ru_tun" to="ru_tun_out"/>
  <line from="bw" to="bw_out"/>
  <line from="bw2" to="bw2_out"/>
  <line from="cnt" to="int_cnt"/>
  <line from="int_cnt" to="int_cnt_out"/>
</diagram>
