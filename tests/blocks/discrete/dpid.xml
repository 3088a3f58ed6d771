<?xml version="1.0" encoding="UTF-8"?>
<!--
  DiscretePID, for the golden trace test (dpid_ref.py: the difference
  equations in NumPy).  h = 0.01, the controllers at T = 0.05 (every 5th
  step), e = sin 2t sampled at the hits and the outputs held between.
  dpid_default: P = I = 1.  dpid_full: P = 2, I = 1, D = 0.5, N = 10
  (N T = 0.5).  dpid_clamp: P = 1, I = 3, D = 0.2, N = 10 within
  [-0.8, 0.8], clamping anti-windup.  dpid_back: the same with
  back-calculation, Kb = 2.  dpid_ic: P = 0, I = 2, ic = -1.
  dpid_tun's P is the tunable kp (the batch test's sweep).  dpid_loop
  controls the plant 1/(s + 1) from r = 1, limited to [-2, 2]
  (back-calculation; the plant integrated by rk4, the reference steps it
  exactly over each held command).
-->
<diagram name="dpid">
  <solver method="rk4" step="0.01" stop="3"/>
  <param name="kp" value="1.5"/>
  <block type="Sine" name="e" frequency="2"/>
  <block type="Step" name="r" time="0"/>
  <block type="DiscretePID" name="dpid_default" sample="0.05"/>
  <block type="DiscretePID" name="dpid_full" P="2" D="0.5" N="10"
         sample="0.05"/>
  <block type="DiscretePID" name="dpid_clamp" I="3" D="0.2" N="10" upper="0.8"
         lower="-0.8" sample="0.05"/>
  <block type="DiscretePID" name="dpid_back" I="3" D="0.2" N="10" upper="0.8"
         lower="-0.8" antiwindup="backcalc" Kb="2" sample="0.05"/>
  <block type="DiscretePID" name="dpid_ic" P="0" I="2" ic="-1" sample="0.05"/>
  <block type="DiscretePID" name="dpid_tun" P="kp" I="0.5" D="0.1" N="5"
         upper="1" sample="0.05"/>
  <block type="Sum" name="err" signs="+-"/>
  <block type="DiscretePID" name="dpid_loop" P="3" I="4" upper="2" lower="-2"
         antiwindup="backcalc" sample="0.05"/>
  <block type="TransferFcn" name="plant" num="1" den="[1 1]"/>
  <block type="Outport" name="dpid_default_out"/>
  <block type="Outport" name="dpid_full_out"/>
  <block type="Outport" name="dpid_clamp_out"/>
  <block type="Outport" name="dpid_back_out"/>
  <block type="Outport" name="dpid_ic_out"/>
  <block type="Outport" name="dpid_tun_out"/>
  <block type="Outport" name="dpid_loop_out"/>
  <block type="Outport" name="plant_out"/>
  <line from="e" to="dpid_default"/>
  <line from="e" to="dpid_full"/>
  <line from="e" to="dpid_clamp"/>
  <line from="e" to="dpid_back"/>
  <line from="e" to="dpid_ic"/>
  <line from="e" to="dpid_tun"/>
  <line from="r" to="err:1"/>
  <line from="plant" to="err:2"/>
  <line from="err" to="dpid_loop"/>
  <line from="dpid_loop" to="plant"/>
  <line from="dpid_default" to="dpid_default_out"/>
  <line from="dpid_full" to="dpid_full_out"/>
  <line from="dpid_clamp" to="dpid_clamp_out"/>
  <line from="dpid_back" to="dpid_back_out"/>
  <line from="dpid_ic" to="dpid_ic_out"/>
  <line from="dpid_tun" to="dpid_tun_out"/>
  <line from="dpid_loop" to="dpid_loop_out"/>
  <line from="plant" to="plant_out"/>
</diagram>
