<?xml version="1.0" encoding="UTF-8"?>
<!--
  PID in the ideal form P (1 + I/s + D N s/(s + N)), for the golden
  trace test (pid_reference.py: the parallel form with P I and P D, in
  closed form and from SciPy's solve_ivp).  h = 1/64, e = sin t.
  pid_ideal: P = kp (2, the batch test's sweep), I = 0.5, D = 0.25,
  N = 20, that is pid.xml's pid_full; pid_ideal_sat the same within
  [-0.8, 0.8] (clamping on P I e); pid_ideal_p0: P = 0, every term 0.
-->
<diagram name="pid_ideal">
  <solver method="rk4" step="1/64" stop="6"/>
  <param name="kp" value="2"/>
  <block type="Sine" name="e"/>
  <block type="PID" name="pid_ideal" P="kp" I="0.5" D="0.25" N="20"
         form="ideal"/>
  <block type="PID" name="pid_ideal_sat" P="kp" I="0.5" D="0.25" N="20"
         upper="0.8" lower="-0.8" form="ideal"/>
  <block type="PID" name="pid_ideal_p0" P="0" I="3" D="1" form="ideal"/>
  <block type="Outport" name="pid_ideal_out"/>
  <block type="Outport" name="pid_ideal_sat_out"/>
  <block type="Outport" name="pid_ideal_p0_out"/>
  <line from="e" to="pid_ideal"/>
  <line from="e" to="pid_ideal_sat"/>
  <line from="e" to="pid_ideal_p0"/>
  <line from="pid_ideal" to="pid_ideal_out"/>
  <line from="pid_ideal_sat" to="pid_ideal_sat_out"/>
  <line from="pid_ideal_p0" to="pid_ideal_p0_out"/>
</diagram>
