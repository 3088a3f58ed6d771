<?xml version="1.0" encoding="UTF-8"?>
<!--
  PID's back-calculation anti-windup and tracking mode, for the golden
  trace test (pid_bc_reference.py: SciPy's solve_ivp at tight
  tolerances).  h = 1/64, e = sin(t).  pid_bc is pid.xml's pid_sat
  (P = 2, I = 1, D = 0.5, N = 20, limits +-0.8) with back-calculation
  Kb = 3 in place of clamping; pid_trk (P = 1, I = 2, limits +-1)
  tracks the constant 0.3 with Kt = 5; pid_bcloop closes a loop around
  the plant 1/(s + 1) from r = 1, limited to [-1.5, 1.5] with
  back-calculation Kb = kb, tunable (the batch test's sweep).
-->
<diagram name="pid_bc">
  <solver method="rk4" step="1/64" stop="6"/>
  <param name="kb" value="2"/>
  <block type="Sine" name="e"/>
  <block type="Step" name="r" time="0"/>
  <block type="Constant" name="track" value="0.3"/>
  <block type="PID" name="pid_bc" P="2" I="1" D="0.5" N="20" upper="0.8"
         lower="-0.8" antiwindup="backcalc" Kb="3"/>
  <block type="PID" name="pid_trk" P="1" I="2" upper="1" lower="-1"
         tracking="on" Kt="5"/>
  <block type="Sum" name="err" signs="+-"/>
  <block type="PID" name="pid_bcloop" P="1" I="2" D="0.1" N="20" upper="1.5"
         lower="-1.5" antiwindup="backcalc" Kb="kb"/>
  <block type="TransferFcn" name="plant" num="1" den="[1 1]"/>
  <block type="Outport" name="pid_bc_out"/>
  <block type="Outport" name="pid_trk_out"/>
  <block type="Outport" name="pid_bcloop_out"/>
  <block type="Outport" name="plant_out"/>
  <line from="e" to="pid_bc"/>
  <line from="e" to="pid_trk:1"/>
  <line from="track" to="pid_trk:2"/>
  <line from="r" to="err:1"/>
  <line from="plant" to="err:2"/>
  <line from="err" to="pid_bcloop"/>
  <line from="pid_bcloop" to="plant"/>
  <line from="pid_bc" to="pid_bc_out"/>
  <line from="pid_trk" to="pid_trk_out"/>
  <line from="pid_bcloop" to="pid_bcloop_out"/>
  <line from="plant" to="plant_out"/>
</diagram>
