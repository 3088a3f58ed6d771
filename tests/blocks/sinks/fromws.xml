<?xml version="1.0" encoding="UTF-8"?>
<!--
  FromWorkspace, for its golden trace (fromws_reference.py, NumPy):
  lin and hold read one table with a jump at t = 1 (times 0 1 1 2 4),
  linear with held ends and held with zero ends; vec a 3 x 2 table
  (times 0.5 1.5 3, the second row's times tunable-free, its values the
  tunable gain g) extrapolated linearly on both sides; one a single
  point at t = 1 with zero ends.  Every time lies on the grid of
  h = 1/8, so the Integrator of vec's first element (piecewise linear,
  continuous) is exact in rk4.  FromFile reads vec's table (with g = 2)
  from fromws_vec.csv, a header row first, and lin's from
  fromws_jump.csv, a comment and a blank line in it.
-->
<diagram name="fromws">
  <solver method="rk4" step="1/8" stop="4"/>
  <param name="g" value="2"/>
  <block type="FromWorkspace" name="lin" time="[0 1 1 2 4]"
         values="[0 2 5 3 3]"/>
  <block type="FromWorkspace" name="hold" time="[0 1 1 2 4]"
         values="[0 2 5 3 3]" interp="hold" extrap="zero"/>
  <block type="FromWorkspace" name="vec" time="[0.5 1.5 3]"
         values="[1 10; g 20; 0 -5]" extrap="linear"/>
  <block type="FromWorkspace" name="one" time="[1]" values="[7 8]" interp="hold"
         extrap="zero"/>
  <block type="FromFile" name="ffvec" file="fromws_vec.csv" extrap="linear"/>
  <block type="FromFile" name="ffjump" file="fromws_jump.csv"/>
  <block type="Demux" name="vd"/>
  <block type="Integrator" name="int_vec"/>
  <block type="Terminator" name="rest"/>
  <block type="Outport" name="lin_out"/>
  <block type="Outport" name="hold_out"/>
  <block type="Outport" name="vec_out"/>
  <block type="Outport" name="one_out"/>
  <block type="Outport" name="int_out"/>
  <block type="Outport" name="ffvec_out"/>
  <block type="Outport" name="ffjump_out"/>
  <line from="lin" to="lin_out"/>
  <line from="hold" to="hold_out"/>
  <line from="vec" to="vec_out"/>
  <line from="one" to="one_out"/>
  <line from="vec" to="vd"/>
  <line from="vd:1" to="int_vec"/>
  <line from="vd:2" to="rest"/>
  <line from="int_vec" to="int_out"/>
  <line from="ffvec" to="ffvec_out"/>
  <line from="ffjump" to="ffjump_out"/>
</diagram>
