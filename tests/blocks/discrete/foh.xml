<?xml version="1.0" encoding="UTF-8"?>
<!-- FirstOrderHold: a sine sampled every 0.1 s and extrapolated (foh),
     the same every 0.025 s, which the 0.01 s grid meets only now and
     then (foh_odd: samples at the first major time from each n*0.025),
     a vector [sine; clock] (foh_vec), and the integral of foh's output,
     which reads it at the solver's stages.  foh_ref.py computes each
     from the formula. -->
<diagram name="foh">
  <solver method="rk4" step="0.01" stop="2"/>
  <param name="g" value="1"/>
  <block type="Sine" name="u" amplitude="g" frequency="3"/>
  <block type="Clock" name="clock"/>
  <block type="Mux" name="uv"/>
  <block type="FirstOrderHold" name="foh" period="0.1"/>
  <block type="FirstOrderHold" name="foh_odd" period="0.025"/>
  <block type="FirstOrderHold" name="foh_vec" period="0.1"/>
  <block type="Integrator" name="area"/>
  <block type="Outport" name="y"/>
  <block type="Outport" name="y_odd"/>
  <block type="Outport" name="y_vec"/>
  <block type="Outport" name="y_area"/>
  <line from="u" to="foh"/>
  <line from="u" to="foh_odd"/>
  <line from="u" to="uv:1"/>
  <line from="clock" to="uv:2"/>
  <line from="uv" to="foh_vec"/>
  <line from="foh" to="area"/>
  <line from="foh" to="y"/>
  <line from="foh_odd" to="y_odd"/>
  <line from="foh_vec" to="y_vec"/>
  <line from="area" to="y_area"/>
</diagram>
