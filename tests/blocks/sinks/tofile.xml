<?xml version="1.0" encoding="UTF-8"?>
<!--
  ToFile, for its tests (tofile.sh): an Integrator of the constant k
  (tunable, 1: x = t exactly on the grid of h = 1/8 to t = 1) logged
  whole to tofile_x.csv, and the Mux [x 0.1 1e-05] every third step to
  tofile_v.csv (steps 0, 3, 6 and the last, 8); reference.py gives both.
-->
<diagram name="tofile">
  <solver method="rk4" step="1/8" stop="1"/>
  <param name="k" value="1"/>
  <block type="Constant" name="one" value="k"/>
  <block type="Integrator" name="x"/>
  <block type="Constant" name="c" value="[0.1 1e-5]"/>
  <block type="Mux" name="v"/>
  <block type="ToFile" name="log_x" file="tofile_x.csv"/>
  <block type="ToFile" name="log_v" file="tofile_v.csv" decimation="3"/>
  <block type="Outport" name="x_out"/>
  <line from="one" to="x"/>
  <line from="x" to="v:1"/>
  <line from="c" to="v:2"/>
  <line from="x" to="log_x"/>
  <line from="v" to="log_v"/>
  <line from="x" to="x_out"/>
</diagram>
