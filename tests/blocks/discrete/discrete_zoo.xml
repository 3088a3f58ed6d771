<?xml version="1.0" encoding="UTF-8"?>
<!--
  Every block with memory, at three discrete rates (one with an offset)
  and at the major steps, reading a continuous sine; an Integrator of a
  held signal checks that the stages see held values.  The reference,
  discrete_zoo_ref.csv, comes from discrete_zoo_ref.py: the blocks'
  difference equations in NumPy, tick by tick.
-->
<diagram name="discrete_zoo">
  <solver method="rk4" step="0.01" stop="2"/>
  <param name="g" value="2"/>
  <block type="Sine" name="src" frequency="3"/>
  <block type="Sine" name="fast" frequency="6"/>
  <block type="Step" name="kick" time="1"/>
  <block type="ZeroOrderHold" name="zoh" sample="0.05"/>
  <block type="UnitDelay" name="ud" ic="0.5" sample="0.1"/>
  <block type="UnitDelay" name="ud_off" ic="-0.25" sample="[0.1 0.03]"/>
  <block type="Memory" name="mem"/>
  <block type="DiscreteIntegrator" name="dif" gain="g" ic="1"/>
  <block type="DiscreteIntegrator" name="dib" method="backward" upper="0.3" lower="-0.2"/>
  <block type="DiscreteIntegrator" name="dit" method="trapezoidal" reset="rising" sample="0.05"/>
  <block type="DiscreteTransferFcn" name="dtf" num="[0.5 0.2]" den="[1 -0.6 0.1]"/>
  <block type="DiscreteStateSpace" name="dss" A="[0.9 0.1; -0.1 0.8]" B="[1; 0.5]" C="[1 0]" D="0.2" sample="0.02"/>
  <block type="Relay" name="relay" on="0.5" off="-0.5" onvalue="2" offvalue="-1"/>
  <block type="RateLimiter" name="rl" rising="2" falling="-1"/>
  <block type="Integrator" name="integ"/>
  <block type="Mux" name="all" inputs="13"/>
  <block type="Outport" name="y"/>
  <line from="src" to="zoh"/>
  <line from="src" to="ud"/>
  <line from="src" to="ud_off"/>
  <line from="src" to="mem"/>
  <line from="zoh" to="dif"/>
  <line from="zoh" to="dib"/>
  <line from="zoh" to="dit:1"/>
  <line from="kick" to="dit:2"/>
  <line from="zoh" to="dtf"/>
  <line from="src" to="dss"/>
  <line from="src" to="relay"/>
  <line from="fast" to="rl"/>
  <line from="ud" to="integ"/>
  <line from="zoh" to="all:1"/>
  <line from="ud" to="all:2"/>
  <line from="ud_off" to="all:3"/>
  <line from="mem" to="all:4"/>
  <line from="dif" to="all:5"/>
  <line from="dib" to="all:6"/>
  <line from="dit" to="all:7"/>
  <line from="dtf" to="all:8"/>
  <line from="dss" to="all:9"/>
  <line from="relay" to="all:10"/>
  <line from="rl" to="all:11"/>
  <line from="integ" to="all:12"/>
  <line from="kick" to="all:13"/>
  <line from="all" to="y"/>
</diagram>
