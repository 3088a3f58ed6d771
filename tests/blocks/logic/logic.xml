<?xml version="1.0" encoding="UTF-8"?>
<!--
  DetectRisePositive, DetectFallNegative, DetectChange, HitCrossing,
  Backlash, MinMaxRunningResettable, CoulombViscousFriction,
  SaturationDynamic, DeadZoneDynamic and IntervalTestDynamic, for the
  golden trace test
  (reference.py, which steps the definitions of docs/blocks.md over the
  grid).  h = 1/64; the inputs meet their edges on the grid: x = t - 2
  is 0 at t = 2, tri (period 2, -1 at 0, 1 at 1) is 0 at 0.5, 1.5, ...
  and 0.5 at 0.75, 1.25, ...; stairs (period 3) is 0, then 1 from t = 1,
  -1 from t = 2, and z = 0.5 - t/2 starts positive, so that the ic of
  a detector decides its first output.  The dynamic limits are up =
  1.5 - t/2 (below lo = -0.25 after t = 3.5) and the vector [1 0.5].
  The running max and min reset from t = 2.5 on (rst_pulse) and while
  stairs is nonzero.  int_bl integrates bl (held over
  each step: h times the sum of the samples before).  The tunable off is
  the batch test's sweep (hc_tun's offset and bl_tun's width).
-->
<diagram name="logic">
  <solver method="rk4" step="1/64" stop="4"/>
  <param name="off" value="0.5"/>
  <block type="Ramp" name="x" initial="-2"/>
  <block type="Ramp" name="z" initial="0.5" slope="-0.5"/>
  <block type="RepeatingSequence" name="tri" time="[0 1 2]" values="[-1 1 -1]"/>
  <block type="RepeatingSequence" name="stairs" time="[0 1 1 2 2 3]" values="[0 0 1 1 -1 -1]"/>
  <block type="Mux" name="xt"/>
  <block type="DetectRisePositive" name="rise_tri"/>
  <block type="DetectRisePositive" name="rise_stairs"/>
  <block type="DetectRisePositive" name="rise_z0"/>
  <block type="DetectRisePositive" name="rise_z1" ic="1"/>
  <block type="DetectRisePositive" name="rise_vec"/>
  <block type="DetectFallNegative" name="fall_tri"/>
  <block type="DetectFallNegative" name="fall_stairs"/>
  <block type="DetectFallNegative" name="fall_x" ic="-1"/>
  <block type="DetectFallNegative" name="fall_vec" ic="[0 -1]"/>
  <block type="DetectChange" name="chg_stairs"/>
  <block type="DetectChange" name="chg_z" ic="0.5"/>
  <block type="DetectChange" name="chg_vec"/>
  <block type="HitCrossing" name="hc_x"/>
  <block type="HitCrossing" name="hc_up" offset="0.5" direction="rising"/>
  <block type="HitCrossing" name="hc_down" offset="0.5" direction="falling"/>
  <block type="HitCrossing" name="hc_either" direction="either"/>
  <block type="HitCrossing" name="hc_peak" offset="1" direction="rising"/>
  <block type="HitCrossing" name="hc_vec" offset="-0.5"/>
  <block type="HitCrossing" name="hc_tun" offset="off" direction="falling"/>
  <block type="Backlash" name="bl" width="0.5"/>
  <block type="Backlash" name="bl_default"/>
  <block type="Backlash" name="bl_vec" width="1.5" ic="[-1 0.25]"/>
  <block type="Backlash" name="bl_zero" width="0"/>
  <block type="Backlash" name="bl_tun" width="off"/>
  <block type="CoulombViscousFriction" name="cvf_x" offset="1" gain="2"/>
  <block type="CoulombViscousFriction" name="cvf_default"/>
  <block type="CoulombViscousFriction" name="cvf_vec" offset="[1 0.5]" gain="[0.5 3]"/>
  <block type="CoulombViscousFriction" name="cvf_widen" offset="[0.25 0.5 0.75]" gain="0"/>
  <block type="Ramp" name="up" initial="1.5" slope="-0.5"/>
  <block type="Constant" name="lo" value="-0.25"/>
  <block type="Constant" name="upv" value="[1 0.5]"/>
  <block type="SaturationDynamic" name="satd"/>
  <block type="SaturationDynamic" name="satd_vec"/>
  <block type="DeadZoneDynamic" name="dzd"/>
  <block type="DeadZoneDynamic" name="dzd_vec"/>
  <block type="Step" name="rst" time="2.5"/>
  <block type="CompareToConstant" name="rst_pulse" operator="==" constant="1"/>
  <block type="MinMaxRunningResettable" name="mmr_max"/>
  <block type="MinMaxRunningResettable" name="mmr_min" function="min" ic="0.5"/>
  <block type="MinMaxRunningResettable" name="mmr_vec" ic="[-3 0]"/>
  <block type="IntervalTestDynamic" name="itd"/>
  <block type="IntervalTestDynamic" name="itd_open" lowerend="open" upperend="open"/>
  <block type="IntervalTestDynamic" name="itd_vec" upperend="open"/>
  <block type="Integrator" name="int_bl"/>
  <block type="Outport" name="rise_tri_out"/>
  <block type="Outport" name="rise_stairs_out"/>
  <block type="Outport" name="rise_z0_out"/>
  <block type="Outport" name="rise_z1_out"/>
  <block type="Outport" name="rise_vec_out"/>
  <block type="Outport" name="fall_tri_out"/>
  <block type="Outport" name="fall_stairs_out"/>
  <block type="Outport" name="fall_x_out"/>
  <block type="Outport" name="fall_vec_out"/>
  <block type="Outport" name="chg_stairs_out"/>
  <block type="Outport" name="chg_z_out"/>
  <block type="Outport" name="chg_vec_out"/>
  <block type="Outport" name="hc_x_out"/>
  <block type="Outport" name="hc_up_out"/>
  <block type="Outport" name="hc_down_out"/>
  <block type="Outport" name="hc_either_out"/>
  <block type="Outport" name="hc_peak_out"/>
  <block type="Outport" name="hc_vec_out"/>
  <block type="Outport" name="hc_tun_out"/>
  <block type="Outport" name="bl_out"/>
  <block type="Outport" name="bl_default_out"/>
  <block type="Outport" name="bl_vec_out"/>
  <block type="Outport" name="bl_zero_out"/>
  <block type="Outport" name="bl_tun_out"/>
  <block type="Outport" name="cvf_x_out"/>
  <block type="Outport" name="cvf_default_out"/>
  <block type="Outport" name="cvf_vec_out"/>
  <block type="Outport" name="cvf_widen_out"/>
  <block type="Outport" name="int_bl_out"/>
  <line from="x" to="xt:1"/>
  <line from="tri" to="xt:2"/>
  <line from="tri" to="rise_tri"/>
  <line from="stairs" to="rise_stairs"/>
  <line from="z" to="rise_z0"/>
  <line from="z" to="rise_z1"/>
  <line from="xt" to="rise_vec"/>
  <line from="tri" to="fall_tri"/>
  <line from="stairs" to="fall_stairs"/>
  <line from="x" to="fall_x"/>
  <line from="xt" to="fall_vec"/>
  <line from="stairs" to="chg_stairs"/>
  <line from="z" to="chg_z"/>
  <line from="xt" to="chg_vec"/>
  <line from="x" to="hc_x"/>
  <line from="tri" to="hc_up"/>
  <line from="tri" to="hc_down"/>
  <line from="tri" to="hc_either"/>
  <line from="tri" to="hc_peak"/>
  <line from="xt" to="hc_vec"/>
  <line from="tri" to="hc_tun"/>
  <line from="tri" to="bl"/>
  <line from="x" to="bl_default"/>
  <line from="xt" to="bl_vec"/>
  <line from="tri" to="bl_zero"/>
  <line from="tri" to="bl_tun"/>
  <line from="x" to="cvf_x"/>
  <line from="tri" to="cvf_default"/>
  <line from="xt" to="cvf_vec"/>
  <line from="z" to="cvf_widen"/>
  <line from="bl" to="int_bl"/>
  <line from="rise_tri" to="rise_tri_out"/>
  <line from="rise_stairs" to="rise_stairs_out"/>
  <line from="rise_z0" to="rise_z0_out"/>
  <line from="rise_z1" to="rise_z1_out"/>
  <line from="rise_vec" to="rise_vec_out"/>
  <line from="fall_tri" to="fall_tri_out"/>
  <line from="fall_stairs" to="fall_stairs_out"/>
  <line from="fall_x" to="fall_x_out"/>
  <line from="fall_vec" to="fall_vec_out"/>
  <line from="chg_stairs" to="chg_stairs_out"/>
  <line from="chg_z" to="chg_z_out"/>
  <line from="chg_vec" to="chg_vec_out"/>
  <line from="hc_x" to="hc_x_out"/>
  <line from="hc_up" to="hc_up_out"/>
  <line from="hc_down" to="hc_down_out"/>
  <line from="hc_either" to="hc_either_out"/>
  <line from="hc_peak" to="hc_peak_out"/>
  <line from="hc_vec" to="hc_vec_out"/>
  <line from="hc_tun" to="hc_tun_out"/>
  <line from="bl" to="bl_out"/>
  <line from="bl_default" to="bl_default_out"/>
  <line from="bl_vec" to="bl_vec_out"/>
  <line from="bl_zero" to="bl_zero_out"/>
  <line from="bl_tun" to="bl_tun_out"/>
  <line from="cvf_x" to="cvf_x_out"/>
  <line from="cvf_default" to="cvf_default_out"/>
  <line from="cvf_vec" to="cvf_vec_out"/>
  <line from="cvf_widen" to="cvf_widen_out"/>
  <line from="int_bl" to="int_bl_out"/>
  <block type="Outport" name="satd_out"/>
  <block type="Outport" name="satd_vec_out"/>
  <block type="Outport" name="dzd_out"/>
  <block type="Outport" name="dzd_vec_out"/>
  <line from="up" to="satd:1"/>
  <line from="tri" to="satd:2"/>
  <line from="lo" to="satd:3"/>
  <line from="upv" to="satd_vec:1"/>
  <line from="xt" to="satd_vec:2"/>
  <line from="lo" to="satd_vec:3"/>
  <line from="up" to="dzd:1"/>
  <line from="tri" to="dzd:2"/>
  <line from="lo" to="dzd:3"/>
  <line from="upv" to="dzd_vec:1"/>
  <line from="xt" to="dzd_vec:2"/>
  <line from="lo" to="dzd_vec:3"/>
  <line from="satd" to="satd_out"/>
  <line from="satd_vec" to="satd_vec_out"/>
  <line from="dzd" to="dzd_out"/>
  <line from="dzd_vec" to="dzd_vec_out"/>
  <block type="Outport" name="mmr_max_out"/>
  <block type="Outport" name="mmr_min_out"/>
  <block type="Outport" name="mmr_vec_out"/>
  <line from="rst" to="rst_pulse"/>
  <line from="tri" to="mmr_max:1"/>
  <line from="rst_pulse" to="mmr_max:2"/>
  <line from="tri" to="mmr_min:1"/>
  <line from="stairs" to="mmr_min:2"/>
  <line from="xt" to="mmr_vec:1"/>
  <line from="rst_pulse" to="mmr_vec:2"/>
  <line from="mmr_max" to="mmr_max_out"/>
  <line from="mmr_min" to="mmr_min_out"/>
  <line from="mmr_vec" to="mmr_vec_out"/>
  <block type="Outport" name="itd_out"/>
  <block type="Outport" name="itd_open_out"/>
  <block type="Outport" name="itd_vec_out"/>
  <line from="up" to="itd:1"/>
  <line from="tri" to="itd:2"/>
  <line from="lo" to="itd:3"/>
  <line from="up" to="itd_open:1"/>
  <line from="tri" to="itd_open:2"/>
  <line from="lo" to="itd_open:3"/>
  <line from="upv" to="itd_vec:1"/>
  <line from="xt" to="itd_vec:2"/>
  <line from="lo" to="itd_vec:3"/>
  <line from="itd" to="itd_out"/>
  <line from="itd_open" to="itd_open_out"/>
  <line from="itd_vec" to="itd_vec_out"/>
</diagram>
