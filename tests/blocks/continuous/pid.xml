<?xml version="1.0" encoding="UTF-8"?>
<!--
  PID, for the golden trace test (reference.py: the open-loop responses
  to a sine in closed form, the clamped ones from SciPy's solve_ivp at
  tight tolerances).  h = 1/64.  e is sin(t), 0 at t = 0, so the
  derivative filter starts without a kick.  pid_default is P = I = 1,
  D = 0: sin t + 1 - cos t.  pid_full adds D = 0.5 through the filter
  N = 20.  pid_sat is the same controller limited to [-0.8, 0.8], its
  integral clamped while the output is beyond a limit and I e drives it
  further.  pid_loop closes a loop around the plant 1/(s + 1) (plant)
  from r = 1 at t = 0: limited to [-1.5, 1.5], it starts saturated.
  pid_tun's P is the tunable kp (the batch test's sweep).
-->
<diagram name="pid">
  <solver method="rk4" step="1/64" stop="6"/>
  <param name="kp" value="2"/>
  <block type="Sine" name="e"/>
  <block type="Step" name="r" time="0"/>
  <block type="PID" name="pid_default"/>
  <block type="PID" name="pid_full" P="2" I="1" D="0.5" N="20"/>
  <block type="PID" name="pid_sat" P="2" I="1" D="0.5" N="20" upper="0.8" lower="-0.8"/>
  <block type="PID" name="pid_ic" P="0" I="3" ic="-1"/>
  <block type="PID" name="pid_tun" P="kp" I="0.5" D="0.25" N="10" upper="1"/>
  <block type="Sum" name="err" signs="+-"/>
  <block type="PID" name="pid_loop" P="1" I="2" D="0.1" N="20" upper="1.5" lower="-1.5"/>
  <block type="TransferFcn" name="plant" num="1" den="[1 1]"/>
  <block type="Outport" name="pid_default_out"/>
  <block type="Outport" name="pid_full_out"/>
  <block type="Outport" name="pid_sat_out"/>
  <block type="Outport" name="pid_ic_out"/>
  <block type="Outport" name="pid_tun_out"/>
  <block type="Outport" name="pid_loop_out"/>
  <block type="Outport" name="plant_out"/>
  <line from="e" to="pid_default"/>
  <line from="e" to="pid_full"/>
  <line from="e" to="pid_sat"/>
  <line from="e" to="pid_ic"/>
  <line from="e" to="pid_tun"/>
  <line from="r" to="err:1"/>
  <line from="plant" to="err:2"/>
  <line from="err" to="pid_loop"/>
  <line from="pid_loop" to="plant"/>
  <line from="pid_default" to="pid_default_out"/>
  <line from="pid_full" to="pid_full_out"/>
  <line from="pid_sat" to="pid_sat_out"/>
  <line from="pid_ic" to="pid_ic_out"/>
  <line from="pid_tun" to="pid_tun_out"/>
  <line from="pid_loop" to="pid_loop_out"/>
  <line from="plant" to="plant_out"/>
</diagram>
