<?xml version="1.0" encoding="UTF-8"?>
<!--
  Two oscillators of the same shape, x'' + w2 x = sin(2 t) with w2 = 2
  and w2 = 9, each a TransferFcn driven by the same Sine and read by no
  derivative: blockc steps them together in one lane loop, so this model
  tests that path (sources at the stage times inside the lanes) for the
  order of every method (tests/unit/test_convergence.c) and against CVODE.
  A third, coupled oscillator (Integrators in a loop) takes the ordinary
  path beside them.  Exact solutions, from rest:
    w2 = 2: sin(sqrt(2) t) / sqrt(2) - sin(2t) / 2
    w2 = 9: sin(2t) / 5 - (2/15) sin 3t
    coupled, v'' + v = sin(2t): (2 sin t - sin 2t) / 3
-->
<diagram name="lane_oscillators">
  <solver method="rk4" step="0.01" stop="4"/>
  <block type="Sine" name="force" frequency="2"/>
  <block type="TransferFcn" name="slow" num="1" den="[1 0 2]"/>
  <block type="TransferFcn" name="fast" num="1" den="[1 0 9]"/>
  <block type="Sum" name="accel" signs="+-"/>
  <block type="Integrator" name="speed"/>
  <block type="Integrator" name="position"/>
  <block type="Outport" name="x1"/>
  <block type="Outport" name="x3"/>
  <block type="Outport" name="v"/>
  <line from="force" to="slow"/>
  <line from="force" to="fast"/>
  <line from="force" to="accel:1"/>
  <line from="position" to="accel:2"/>
  <line from="accel" to="speed"/>
  <line from="speed" to="position"/>
  <line from="slow" to="x1"/>
  <line from="fast" to="x3"/>
  <line from="position" to="v"/>
</diagram>
