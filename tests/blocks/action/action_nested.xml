<?xml version="1.0" encoding="UTF-8"?>
<!--
  Action subsystems nested and mixed with memory: an If on the clock
  (else="no", so that at times no branch runs) choosing between a
  subsystem that holds a UnitDelay and a SwitchCase over three inner
  action subsystems merged inside it (2-wide), and one that muxes the
  clock; the outer Merge (ic [-1 -2]) holds where neither runs.  The
  partition attributes put the If and b on rank 1, a and the Merge on
  rank 0, so that action signals cross between MPI ranks.  The
  reference, action_nested.csv, comes from action_nested_reference.py.
-->
<diagram name="action_nested">
  <solver method="rk4" step="0.125" stop="4"/>
  <param name="g" value="1"/>
  <block type="Clock" name="t" partition="1"/>
  <block type="If" name="sel" if="u1 &lt; 1 || u1 >= 3"
         elseif="~(u1 - 2 * 1 &lt; 0) &amp;&amp; u1 ~= 2.5" else="no"
         partition="1"/>
  <subsystem name="a" partition="0">
    <block type="Inport" name="u" port="1"/>
    <block type="ActionPort" name="act"/>
    <block type="UnitDelay" name="d" sample="0.25"/>
    <block type="SwitchCase" name="sw" cases="[0] [3]"/>
    <subsystem name="p">
      <block type="ActionPort" name="act"/>
      <block type="Constant" name="c" value="[1 2]"/>
      <block type="Outport" name="y" port="1"/>
      <line from="c" to="y"/>
    </subsystem>
    <subsystem name="q">
      <block type="ActionPort" name="act"/>
      <block type="Constant" name="c" value="[3 4]"/>
      <block type="Outport" name="y" port="1"/>
      <line from="c" to="y"/>
    </subsystem>
    <subsystem name="r">
      <block type="ActionPort" name="act"/>
      <block type="Constant" name="c" value="[5 6]"/>
      <block type="Outport" name="y" port="1"/>
      <line from="c" to="y"/>
    </subsystem>
    <block type="Merge" name="mi" inputs="3"/>
    <block type="Outport" name="y" port="1"/>
    <block type="Outport" name="z" port="2"/>
    <line from="u" to="d"/>
    <line from="d" to="y"/>
    <line from="u" to="sw"/>
    <line from="sw:1" to="p:1"/>
    <line from="sw:2" to="q:1"/>
    <line from="sw:3" to="r:1"/>
    <line from="p" to="mi:1"/>
    <line from="q" to="mi:2"/>
    <line from="r" to="mi:3"/>
    <line from="mi" to="z"/>
  </subsystem>
  <subsystem name="b" partition="1">
    <block type="Inport" name="u" port="1"/>
    <block type="ActionPort" name="act"/>
    <block type="Gain" name="k" k="-g"/>
    <block type="Mux" name="v"/>
    <block type="Outport" name="y" port="1"/>
    <line from="u" to="v:1"/>
    <line from="u" to="k"/>
    <line from="k" to="v:2"/>
    <line from="v" to="y"/>
  </subsystem>
  <block type="Merge" name="m" ic="[-1 -2]" partition="0"/>
  <block type="Mux" name="all" inputs="3"/>
  <block type="Outport" name="y"/>
  <line from="t" to="sel"/>
  <line from="t" to="a:1"/>
  <line from="sel:1" to="a:2"/>
  <line from="t" to="b:1"/>
  <line from="sel:2" to="b:2"/>
  <line from="a:2" to="m:1"/>
  <line from="b" to="m:2"/>
  <line from="m" to="all:1"/>
  <line from="a:1" to="all:2"/>
  <line from="a:2" to="all:3"/>
  <line from="all" to="y"/>
</diagram>
