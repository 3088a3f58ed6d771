<?xml version="1.0" encoding="UTF-8"?>
<!--
  The piecewise and logic blocks, for the golden trace test
  (reference.py): MinMax, DeadZone, Quantizer, Switch,
  RelationalOperator, Logic, Selector, Concatenate, Ground and
  Terminator.  Their inputs are x = t - 2 and z = 1 - 0.75 t on the grid
  of h = 1/64: every value is a short binary fraction, computed exactly
  here and in the reference, so each comparison comes out the same in
  both and the edges are met on purpose: x = 0 (t = 2) at the Switch
  thresholds, x = 0.5 = c (t = 2.5) at the relational operators and the
  Switch's u2 > 0.5, x = +-0.25 (t = 1.75, 2.25) at ties of the
  Quantizer (halves away from zero), x = -0.5 and 1 at the dead zone's
  ends, z = -0.5 (t = 2) at the vector dead zone's end.  The tunable thr
  is the batch test's sweep.
-->
<diagram name="nl_switch">
  <solver method="rk4" step="1/64" stop="4"/>
  <param name="thr" value="0.5"/>
  <block type="Ramp" name="x" slope="1" start="0" initial="-2"/>
  <block type="Ramp" name="z" slope="-0.75" start="0" initial="1"/>
  <block type="Constant" name="c" value="0.5"/>
  <block type="Ground" name="gnd"/>
  <block type="Concatenate" name="xzc" inputs="3"/>
  <block type="Concatenate" name="xz" inputs="2"/>
  <block type="Terminator" name="unused"/>

  <block type="MinMax" name="min_xz" function="min" inputs="2"/>
  <block type="MinMax" name="max_xzc" function="max" inputs="3"/>
  <block type="MinMax" name="min_of" function="min"/>
  <block type="MinMax" name="max_of" function="max" inputs="1"/>
  <block type="MinMax" name="max_vs" function="max" inputs="2"/>

  <block type="DeadZone" name="dz" start="-0.5" end="1"/>
  <block type="DeadZone" name="dz_point" start="0.25" end="0.25"/>
  <block type="DeadZone" name="dz_vec" start="[-1 -0.5]" end="[0.5 0]"/>
  <block type="Quantizer" name="q_half" interval="0.5"/>
  <block type="Quantizer" name="q_03" interval="0.3"/>
  <block type="Quantizer" name="q_vec" interval="[0.25 1]"/>
  <block type="Quantizer" name="q1x" interval="1"/>
  <block type="Quantizer" name="q1z" interval="1"/>

  <block type="Switch" name="sw_ge" criteria="u2>=threshold" threshold="0"/>
  <block type="Switch" name="sw_gt" criteria="u2>threshold" threshold="thr"/>
  <block type="Switch" name="sw_ne" criteria="u2~=0"/>
  <block type="Switch" name="sw_vec" threshold="[0 -0.5]"/>

  <block type="RelationalOperator" name="eq" operator="=="/>
  <block type="RelationalOperator" name="ne" operator="~="/>
  <block type="RelationalOperator" name="lt" operator="&lt;"/>
  <block type="RelationalOperator" name="le" operator="&lt;="/>
  <block type="RelationalOperator" name="gt" operator=">"/>
  <block type="RelationalOperator" name="ge" operator=">="/>

  <block type="Concatenate" name="ab" inputs="2"/>
  <block type="Logic" name="and"/>
  <block type="Logic" name="or" operator="OR"/>
  <block type="Logic" name="nand" operator="NAND"/>
  <block type="Logic" name="nor" operator="NOR"/>
  <block type="Logic" name="xor" operator="XOR" inputs="3"/>
  <block type="Logic" name="not" operator="NOT" inputs="1"/>
  <block type="Logic" name="and_of" operator="AND" inputs="1"/>
  <block type="Logic" name="xor_of" operator="XOR" inputs="1"/>
  <block type="Logic" name="or_vec" operator="OR" inputs="2"/>

  <block type="Selector" name="sel" indices="[3 1 1 2]"/>

  <!-- A state, which the batch target needs (see CMakeLists.txt). -->
  <block type="Integrator" name="integral"/>
  <block type="Outport" name="min_xz_out"/>
  <block type="Outport" name="max_xzc_out"/>
  <block type="Outport" name="min_of_out"/>
  <block type="Outport" name="max_of_out"/>
  <block type="Outport" name="max_vs_out"/>
  <block type="Outport" name="dz_out"/>
  <block type="Outport" name="dz_point_out"/>
  <block type="Outport" name="dz_vec_out"/>
  <block type="Outport" name="q_half_out"/>
  <block type="Outport" name="q_03_out"/>
  <block type="Outport" name="q_vec_out"/>
  <block type="Outport" name="sw_ge_out"/>
  <block type="Outport" name="sw_gt_out"/>
  <block type="Outport" name="sw_ne_out"/>
  <block type="Outport" name="sw_vec_out"/>
  <block type="Outport" name="eq_out"/>
  <block type="Outport" name="ne_out"/>
  <block type="Outport" name="lt_out"/>
  <block type="Outport" name="le_out"/>
  <block type="Outport" name="gt_out"/>
  <block type="Outport" name="ge_out"/>
  <block type="Outport" name="and_out"/>
  <block type="Outport" name="or_out"/>
  <block type="Outport" name="nand_out"/>
  <block type="Outport" name="nor_out"/>
  <block type="Outport" name="xor_out"/>
  <block type="Outport" name="not_out"/>
  <block type="Outport" name="and_of_out"/>
  <block type="Outport" name="xor_of_out"/>
  <block type="Outport" name="or_vec_out"/>
  <block type="Outport" name="sel_out"/>

  <block type="Outport" name="int_z"/>
  <line from="x" to="xzc:1"/>
  <line from="z" to="xzc:2"/>
  <line from="c" to="xzc:3"/>
  <line from="x" to="xz:1"/>
  <line from="z" to="xz:2"/>
  <line from="z" to="unused"/>

  <line from="x" to="min_xz:1"/>
  <line from="z" to="min_xz:2"/>
  <line from="x" to="max_xzc:1"/>
  <line from="z" to="max_xzc:2"/>
  <line from="c" to="max_xzc:3"/>
  <line from="xzc" to="min_of"/>
  <line from="xzc" to="max_of"/>
  <line from="xzc" to="max_vs:1"/>
  <line from="gnd" to="max_vs:2"/>

  <line from="x" to="dz"/>
  <line from="x" to="dz_point"/>
  <line from="xz" to="dz_vec"/>
  <line from="x" to="q_half"/>
  <line from="z" to="q_03"/>
  <line from="xz" to="q_vec"/>
  <line from="x" to="q1x"/>
  <line from="z" to="q1z"/>

  <line from="z" to="sw_ge:1"/>
  <line from="x" to="sw_ge:2"/>
  <line from="gnd" to="sw_ge:3"/>
  <line from="z" to="sw_gt:1"/>
  <line from="x" to="sw_gt:2"/>
  <line from="c" to="sw_gt:3"/>
  <line from="x" to="sw_ne:1"/>
  <line from="q_half" to="sw_ne:2"/>
  <line from="z" to="sw_ne:3"/>
  <line from="c" to="sw_vec:1"/>
  <line from="xz" to="sw_vec:2"/>
  <line from="gnd" to="sw_vec:3"/>

  <line from="x" to="eq:1"/>
  <line from="c" to="eq:2"/>
  <line from="x" to="ne:1"/>
  <line from="c" to="ne:2"/>
  <line from="x" to="lt:1"/>
  <line from="c" to="lt:2"/>
  <line from="x" to="le:1"/>
  <line from="c" to="le:2"/>
  <line from="x" to="gt:1"/>
  <line from="c" to="gt:2"/>
  <line from="x" to="ge:1"/>
  <line from="c" to="ge:2"/>

  <line from="q1x" to="ab:1"/>
  <line from="q1z" to="ab:2"/>
  <line from="q1x" to="and:1"/>
  <line from="q1z" to="and:2"/>
  <line from="q1x" to="or:1"/>
  <line from="q1z" to="or:2"/>
  <line from="q1x" to="nand:1"/>
  <line from="q1z" to="nand:2"/>
  <line from="q1x" to="nor:1"/>
  <line from="q1z" to="nor:2"/>
  <line from="q1x" to="xor:1"/>
  <line from="q1z" to="xor:2"/>
  <line from="gt" to="xor:3"/>
  <line from="q1x" to="not"/>
  <line from="ab" to="and_of"/>
  <line from="ab" to="xor_of"/>
  <line from="ab" to="or_vec:1"/>
  <line from="gt" to="or_vec:2"/>

  <line from="xzc" to="sel"/>

  <line from="min_xz" to="min_xz_out"/>
  <line from="max_xzc" to="max_xzc_out"/>
  <line from="min_of" to="min_of_out"/>
  <line from="max_of" to="max_of_out"/>
  <line from="max_vs" to="max_vs_out"/>
  <line from="dz" to="dz_out"/>
  <line from="dz_point" to="dz_point_out"/>
  <line from="dz_vec" to="dz_vec_out"/>
  <line from="q_half" to="q_half_out"/>
  <line from="q_03" to="q_03_out"/>
  <line from="q_vec" to="q_vec_out"/>
  <line from="sw_ge" to="sw_ge_out"/>
  <line from="sw_gt" to="sw_gt_out"/>
  <line from="sw_ne" to="sw_ne_out"/>
  <line from="sw_vec" to="sw_vec_out"/>
  <line from="eq" to="eq_out"/>
  <line from="ne" to="ne_out"/>
  <line from="lt" to="lt_out"/>
  <line from="le" to="le_out"/>
  <line from="gt" to="gt_out"/>
  <line from="ge" to="ge_out"/>
  <line from="and" to="and_out"/>
  <line from="or" to="or_out"/>
  <line from="nand" to="nand_out"/>
  <line from="nor" to="nor_out"/>
  <line from="xor" to="xor_out"/>
  <line from="not" to="not_out"/>
  <line from="and_of" to="and_of_out"/>
  <line from="xor_of" to="xor_of_out"/>
  <line from="or_vec" to="or_vec_out"/>
  <line from="sel" to="sel_out"/>
  <line from="z" to="integral"/>
  <line from="integral" to="int_z"/>
</diagram>
