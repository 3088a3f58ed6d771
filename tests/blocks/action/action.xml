<?xml version="1.0" encoding="UTF-8"?>
<!--
  Conditionally executed (action) subsystems: an If on a sine and the
  clock choosing among a gain, an integrator with held states and a
  constant, merged; a SwitchCase on a ramp whose truncation is a
  staircase, choosing among a constant, a gain and an integrator whose
  states and outputs reset, merged, the Merge holding where no case
  matches.  The reference, action.csv, comes from reference.py (the
  semantics of docs/blocks.md in NumPy, step by step).
-->
<diagram name="action">
  <solver method="rk4" step="0.015625" stop="4"/>
  <param name="k" value="2"/>
  <block type="Sine" name="s" frequency="2"/>
  <block type="Clock" name="t"/>
  <block type="If" name="sel" inputs="2" if="u1 > 0.5 &amp;&amp; u2 &lt; 3.5"
         elseif="u1 &lt; -0.5, u2 >= 3.5"/>
  <subsystem name="gain">
    <block type="Inport" name="u" port="1"/>
    <block type="ActionPort" name="act"/>
    <block type="Gain" name="g" k="k"/>
    <block type="Outport" name="y" port="1"/>
    <line from="u" to="g"/>
    <line from="g" to="y"/>
  </subsystem>
  <subsystem name="integ">
    <block type="Inport" name="u" port="1"/>
    <block type="ActionPort" name="act"/>
    <block type="Integrator" name="x"/>
    <block type="Outport" name="y" port="1"/>
    <line from="u" to="x"/>
    <line from="x" to="y"/>
  </subsystem>
  <subsystem name="quarter">
    <block type="ActionPort" name="act"/>
    <block type="Constant" name="c" value="-0.25"/>
    <block type="Outport" name="y" port="1"/>
    <line from="c" to="y"/>
  </subsystem>
  <block type="Merge" name="m1" inputs="3"/>
  <block type="Ramp" name="r" slope="2" initial="-1"/>
  <block type="SwitchCase" name="sw" cases="{0, [2 3], [1 5]}" default="no"/>
  <subsystem name="ten">
    <block type="ActionPort" name="act"/>
    <block type="Constant" name="c" value="10"/>
    <block type="Outport" name="y" port="1"/>
    <line from="c" to="y"/>
  </subsystem>
  <subsystem name="triple">
    <block type="Inport" name="u" port="1"/>
    <block type="ActionPort" name="act"/>
    <block type="Gain" name="g" k="3"/>
    <block type="Outport" name="y" port="1"/>
    <line from="u" to="g"/>
    <line from="g" to="y"/>
  </subsystem>
  <subsystem name="count">
    <block type="ActionPort" name="act" states="reset" outputs="reset"/>
    <block type="Constant" name="one" value="1"/>
    <block type="Integrator" name="x" ic="0.5"/>
    <block type="Outport" name="y" port="1"/>
    <line from="one" to="x"/>
    <line from="x" to="y"/>
  </subsystem>
  <block type="Merge" name="m2" inputs="3" ic="-7"/>
  <block type="Mux" name="all" inputs="7"/>
  <block type="Outport" name="y"/>
  <line from="s" to="sel:1"/>
  <line from="t" to="sel:2"/>
  <line from="s" to="gain:1"/>
  <line from="sel:1" to="gain:2"/>
  <line from="s" to="integ:1"/>
  <line from="sel:2" to="integ:2"/>
  <line from="sel:4" to="quarter:1"/>
  <line from="gain" to="m1:1"/>
  <line from="integ" to="m1:2"/>
  <line from="quarter" to="m1:3"/>
  <line from="r" to="sw"/>
  <line from="sw:1" to="ten:1"/>
  <line from="r" to="triple:1"/>
  <line from="sw:2" to="triple:2"/>
  <line from="sw:3" to="count:1"/>
  <line from="ten" to="m2:1"/>
  <line from="triple" to="m2:2"/>
  <line from="count" to="m2:3"/>
  <line from="m1" to="all:1"/>
  <line from="gain" to="all:2"/>
  <line from="integ" to="all:3"/>
  <line from="quarter" to="all:4"/>
  <line from="m2" to="all:5"/>
  <line from="triple" to="all:6"/>
  <line from="count" to="all:7"/>
  <line from="all" to="y"/>
</diagram>
