<?xml version="1.0" encoding="UTF-8"?>
<!--
  A DC motor's speed loop: a discrete PID at 1 kHz drives the armature
  voltage, the speed is measured by an incremental encoder, and a load
  torque switches on and off like a PWM-driven brake.  The run stops
  when the motor overspeeds.

  The motor (armature resistance R, inductance L, back-emf and torque
  constant K, rotor inertia J, viscous friction b):

    L di/dt = V - R i - K w,   J dw/dt = K i - b w - TL,   dth/dt = w.

  The encoder: its position reading is delayed by 0.5 ms (the sensor's
  latency, a TransportDelay) and quantized to 4096 counts per turn; the
  controller's speed estimate is the count difference over one period,
  w_est(n) = (thq(n) - thq(n-1))/T.  The PID (parallel form, forward
  Euler, clamping anti-windup) limits the voltage to +-24 V; the
  reference steps to 100 rad/s at 20 ms and by 60 more at 0.5 s, above
  the overspeed limit of 150 rad/s, where StopSimulation ends the run.
  The load is a pulse train of 0.02 N m, on for 50 ms of every 100 ms
  from 0.1 s.

  tests/dcmotor/dc_motor_ref.py computes the same loop in NumPy,
  the motor stepped exactly (matrix exponential) over each 0.1 ms: the
  golden trace.
-->
<diagram name="dc_motor">
  <solver method="rk4" step="1e-4" stop="1"/>
  <param name="R" value="1"/>
  <param name="L" value="0.5e-3"/>
  <param name="K" value="0.05"/>
  <param name="J" value="1e-4"/>
  <param name="b" value="1e-5"/>
  <param name="T" value="1e-3" tunable="false"/>
  <param name="kp" value="0.05"/>
  <param name="ki" value="2"/>
  <param name="kd" value="1e-4"/>
  <param name="wmax" value="150"/>
  <block type="Step" name="ref_step" time="0.02" before="0" after="100"/>
  <block type="Step" name="ref_raise" time="0.5" before="0" after="60"/>
  <block type="Sum" name="reference" signs="++"/>
  <!-- the encoder and the speed estimate -->
  <block type="TransportDelay" name="latency" delay="5e-4" buffer="16"/>
  <block type="Quantizer" name="encoder" interval="2*pi/4096"/>
  <block type="Difference" name="counts" sample="T"/>
  <block type="Gain" name="speed_estimate" k="1/T"/>
  <!-- the controller -->
  <block type="Sum" name="error" signs="+-"/>
  <block type="DiscretePID" name="pid" P="kp" I="ki" D="kd" N="200" upper="24"
         lower="-24" sample="T"/>
  <!-- the load -->
  <block type="PulseGenerator" name="load" amplitude="0.02" period="0.1"
         width="50" delay="0.1"/>
  <!-- the motor -->
  <block type="Gain" name="emf" k="K"/>
  <block type="Gain" name="resistance" k="R"/>
  <block type="Sum" name="coil" signs="+--"/>
  <block type="Gain" name="inv_L" k="1/L"/>
  <block type="Integrator" name="current"/>
  <block type="Gain" name="torque" k="K"/>
  <block type="Gain" name="friction" k="b"/>
  <block type="Sum" name="shaft" signs="+--"/>
  <block type="Gain" name="inv_J" k="1/J"/>
  <block type="Integrator" name="speed"/>
  <block type="Integrator" name="angle"/>
  <!-- the overspeed trip -->
  <block type="CompareToConstant" name="overspeed" operator=">"
         constant="wmax"/>
  <block type="StopSimulation" name="trip"/>
  <block type="Outport" name="w"/>
  <block type="Outport" name="w_est"/>
  <block type="Outport" name="i"/>
  <block type="Outport" name="V"/>
  <line from="ref_step" to="reference:1"/>
  <line from="ref_raise" to="reference:2"/>
  <line from="angle" to="latency"/>
  <line from="latency" to="encoder"/>
  <line from="encoder" to="counts"/>
  <line from="counts" to="speed_estimate"/>
  <line from="reference" to="error:1"/>
  <line from="speed_estimate" to="error:2"/>
  <line from="error" to="pid"/>
  <line from="pid" to="coil:1"/>
  <line from="speed" to="emf"/>
  <line from="emf" to="coil:2"/>
  <line from="current" to="resistance"/>
  <line from="resistance" to="coil:3"/>
  <line from="coil" to="inv_L"/>
  <line from="inv_L" to="current"/>
  <line from="current" to="torque"/>
  <line from="torque" to="shaft:1"/>
  <line from="speed" to="friction"/>
  <line from="friction" to="shaft:2"/>
  <line from="load" to="shaft:3"/>
  <line from="shaft" to="inv_J"/>
  <line from="inv_J" to="speed"/>
  <line from="speed" to="angle"/>
  <line from="speed" to="overspeed"/>
  <line from="overspeed" to="trip"/>
  <line from="speed" to="w"/>
  <line from="speed_estimate" to="w_est"/>
  <line from="current" to="i"/>
  <line from="pid" to="V"/>
</diagram>
