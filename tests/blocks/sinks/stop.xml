<?xml version="1.0" encoding="UTF-8"?>
<!--
  StopSimulation, for its tests (stop.sh): an Integrator of the constant 1
  (x = t exactly on the grid, h = 1/64, every sum a binary fraction)
  crosses the tunable threshold; CompareToConstant >= turns the crossing
  into the StopSimulation's input.  With threshold 0.3 the run stops at
  the first grid time with t >= 0.3, t = 20/64 = 0.3125, of a stop time
  of 1.5 (reference.py); the batch test sweeps the threshold so that
  instances stop at different steps, and one never does.  Two Displays
  show x (by its path) and [x 0.1 1e-05] (labelled v) at the last
  major time.
-->
<diagram name="stop">
  <solver method="rk4" step="1/64" stop="1.5"/>
  <param name="threshold" value="0.3"/>
  <block type="Constant" name="one" value="1"/>
  <block type="Integrator" name="x"/>
  <block type="CompareToConstant" name="past" operator=">="
         constant="threshold"/>
  <block type="StopSimulation" name="stop"/>
  <block type="Constant" name="c" value="[0.1 1e-5]"/>
  <block type="Mux" name="v"/>
  <block type="Display" name="show_x"/>
  <block type="Display" name="show_v" label="v"/>
  <block type="Outport" name="x_out"/>
  <block type="Outport" name="past_out"/>
  <line from="one" to="x"/>
  <line from="x" to="past"/>
  <line from="past" to="stop"/>
  <line from="x" to="x_out"/>
  <line from="past" to="past_out"/>
  <line from="x" to="v:1"/>
  <line from="c" to="v:2"/>
  <line from="x" to="show_x"/>
  <line from="v" to="show_v"/>
</diagram>
