<?xml version="1.0" encoding="UTF-8"?>
<!-- The lift coefficient of the seed paper's aerodynamic model (Zheng,
     Zheng and Han, "COTS and Design Pattern Based High Fidelity Flight
     Simulator Prototype System", sec. IV.B, eq. 7 and Fig. 9): CL over
     54 angles of attack and 7 effective flap deflections, a bicubic
     spline in ppform (53 x 6 pieces).  The table in lift_table.csv is
     made up (tests/blocks/lookup/make_refs.py), smooth and plausible;
     it is not Boeing's.  The angle of attack sweeps from -12 to 45 deg
     and the flap from -2 to 32 deg, beyond the table on both sides,
     where the inputs are clipped to its edges. -->
<diagram name="lift_table">
  <solver method="rk4" step="0.01" stop="20"/>
  <block type="Ramp" name="alpha" slope="2.85" start="0" initial="-12.003"/>
  <block type="Sine" name="flap" amplitude="17" frequency="0.9" bias="15"/>
  <block type="Lookup2D" name="cl" file="lift_table.csv" interp="spline"/>
  <block type="Outport" name="alpha_deg"/>
  <block type="Outport" name="flap_deg"/>
  <block type="Outport" name="CL"/>
  <line from="alpha" to="cl:1"/>
  <line from="flap" to="cl:2"/>
  <line from="alpha" to="alpha_deg"/>
  <line from="flap" to="flap_deg"/>
  <line from="cl" to="CL"/>
</diagram>
