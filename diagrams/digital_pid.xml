<?xml version="1.0" encoding="UTF-8"?>
<!--
  A digital PID controller at 50 Hz drives a continuous plant that the
  solver integrates at 1 kHz: the multirate example.

  The plant is a DC motor's position, P(s) = 20/(s^2 + 2 s).  The
  controller subsystem runs at sample="0.02" (inherited by every block
  inside): a ZeroOrderHold samples the measured position, and with
  e(n) = r(n) - y(n) and T = 0.02 s

    u(n) = kp e(n) + ki T sum_{j<n} e(j) + kd (e(n) - e(n-1)) / T,

  the integral a forward-Euler DiscreteIntegrator, the derivative a
  backward difference through a UnitDelay.  The command, held between
  the controller's hits (a zero-order hold, as a DAC would), is limited
  to +-umax by the actuator.  The reference steps from 0 to 1 at
  t = 0.1 s (on a controller hit).

  tests/blocks/discrete/digital_pid_ref.py computes the same loop with
  the plant discretized exactly (matrix exponential) between
  milliseconds: the golden trace.

  On MPI ranks the controller runs on rank 1, the actuator and the
  plant on rank 0; each rank updates the memory of its own blocks.  The
  reference and the position cross to rank 1 and the controller's
  output to rank 0, in the update at every step and in the outputs at
  every trace row; the stages read only rank 0's held command.
-->
<diagram name="digital_pid">
  <solver method="rk4" step="0.001" stop="3"/>
  <param name="kp" value="0.8"/>
  <param name="ki" value="0.3"/>
  <param name="kd" value="0.06"/>
  <param name="T" value="0.02" tunable="false"/>
  <param name="umax" value="1.5" tunable="false"/>
  <block type="Step" name="reference" time="0.1" before="0" after="1"/>
  <subsystem name="controller" partition="1" sample="T">
    <block type="Inport" name="r" port="1"/>
    <block type="Inport" name="y" port="2"/>
    <block type="ZeroOrderHold" name="adc"/>
    <block type="Sum" name="error" signs="+-"/>
    <block type="Gain" name="proportional" k="kp"/>
    <block type="DiscreteIntegrator" name="integral" gain="ki"/>
    <block type="UnitDelay" name="previous_error"/>
    <block type="Sum" name="difference" signs="+-"/>
    <block type="Gain" name="derivative" k="kd / T"/>
    <block type="Sum" name="pid" signs="+++"/>
    <block type="Outport" name="u" port="1"/>
    <line from="y" to="adc"/>
    <line from="r" to="error:1"/>
    <line from="adc" to="error:2"/>
    <line from="error" to="proportional"/>
    <line from="error" to="integral"/>
    <line from="error" to="previous_error"/>
    <line from="error" to="difference:1"/>
    <line from="previous_error" to="difference:2"/>
    <line from="difference" to="derivative"/>
    <line from="proportional" to="pid:1"/>
    <line from="integral" to="pid:2"/>
    <line from="derivative" to="pid:3"/>
    <line from="pid" to="u"/>
  </subsystem>
  <block type="Saturation" name="actuator" upper="umax" lower="-umax"/>
  <block type="TransferFcn" name="plant" num="20" den="[1 2 0]"/>
  <block type="Outport" name="position"/>
  <block type="Outport" name="command"/>
  <line from="reference" to="controller:1"/>
  <line from="plant" to="controller:2"/>
  <line from="controller" to="actuator"/>
  <line from="actuator" to="plant"/>
  <line from="plant" to="position"/>
  <line from="actuator" to="command"/>
</diagram>
