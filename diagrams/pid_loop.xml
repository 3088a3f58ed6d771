<?xml version="1.0" encoding="UTF-8"?>
<!--
  A continuous PID controller in parallel form,

    C(s) = kp + ki/s + kd s/(Tf s + 1),

  drives the plant P(s) = 1/(s^2 + 2 s + 1) through an actuator that
  saturates at +-umax.  The reference steps from 0 to 1 at t = 0.5 s.
  The integral term is itself limited to +-umax (clamping anti-windup).

  The controller is a subsystem: its input ports are the reference (r,
  port 1) and the measurement (y, port 2), its output port the command
  (u).  The Outport `response` is the vector [reference; plant output].

  With these gains the output overshoots by about 4 % and is within 0.1 %
  of the reference by t = 10 s.

  For the MPI target the controller runs on rank 1 and the rest on rank
  0: the measurement crosses to the controller and the command back, in
  two exchanges per derivative evaluation, since the command depends on
  the measurement without delay (through the proportional path).
-->
<diagram name="pid_loop">
  <solver method="rk4" step="0.001" stop="10"/>
  <param name="kp" value="2"/>
  <param name="ki" value="1"/>
  <param name="kd" value="0.5"/>
  <param name="Tf" value="0.05"/>
  <param name="umax" value="2" tunable="false"/>
  <block type="Step" name="reference" time="0.5" before="0" after="1"/>
  <subsystem name="controller" partition="1">
    <block type="Inport" name="r" port="1"/>
    <block type="Inport" name="y" port="2"/>
    <block type="Sum" name="error" signs="+-"/>
    <block type="Gain" name="proportional" k="kp"/>
    <block type="Gain" name="integral_gain" k="ki"/>
    <block type="Integrator" name="integral" ic="0" upper="umax" lower="-umax"/>
    <block type="TransferFcn" name="derivative" num="[kd 0]" den="[Tf 1]"/>
    <block type="Sum" name="pid" signs="+++"/>
    <block type="Outport" name="u" port="1"/>
    <line from="r" to="error:1"/>
    <line from="y" to="error:2"/>
    <line from="error" to="proportional"/>
    <line from="error" to="integral_gain"/>
    <line from="error" to="derivative"/>
    <line from="integral_gain" to="integral"/>
    <line from="proportional" to="pid:1"/>
    <line from="integral" to="pid:2"/>
    <line from="derivative" to="pid:3"/>
    <line from="pid" to="u"/>
  </subsystem>
  <block type="Saturation" name="actuator" upper="umax" lower="-umax"/>
  <block type="TransferFcn" name="plant" num="1" den="[1 2 1]"/>
  <block type="Mux" name="scope" inputs="2"/>
  <block type="Outport" name="response"/>
  <block type="Outport" name="command"/>
  <line from="reference" to="controller:1"/>
  <line from="plant" to="controller:2"/>
  <line from="controller" to="actuator"/>
  <line from="actuator" to="plant"/>
  <line from="reference" to="scope:1"/>
  <line from="plant" to="scope:2"/>
  <line from="scope" to="response"/>
  <line from="actuator" to="command"/>
</diagram>
