<?xml version="1.0" encoding="UTF-8"?>
<!--
  routing.xml drawn with lines instead of Goto, From and buses (same
  model name, same blocks otherwise; its BusSelector with outputmode
  vector is a Mux here): the generated C of the two must be the same but
  for the file names in its header comments, the structure hash and the
  trace comment of that one block (routing_same.sh).
-->
<diagram name="routing">
  <solver method="rk4" step="1/64" stop="4"/>
  <param name="k" value="0.75"/>
  <block type="Sine" name="s" frequency="2"/>
  <block type="Step" name="st" time="1" after="3"/>
  <block type="Ramp" name="r" slope="0.5"/>
  <block type="Gain" name="ka" k="k"/>
  <block type="Integrator" name="int_a"/>
  <subsystem name="sub">
    <block type="Inport" name="u" port="1"/>
    <block type="Inport" name="s" port="2"/>
    <subsystem name="inner">
      <block type="Inport" name="a" port="1"/>
      <block type="Inport" name="b" port="2"/>
      <block type="Sum" name="sum"/>
      <block type="Gain" name="twice" k="2"/>
      <block type="Outport" name="y" port="1"/>
      <line from="a" to="sum:1"/>
      <line from="b" to="sum:2"/>
      <line from="sum" to="twice"/>
      <line from="twice" to="y"/>
    </subsystem>
    <block type="Outport" name="y" port="1"/>
    <line from="s" to="inner:1"/>
    <line from="u" to="inner:2"/>
    <line from="inner" to="y"/>
  </subsystem>
  <block type="Mux" name="m"/>
  <subsystem name="sub2">
    <block type="Inport" name="s" port="1"/>
    <block type="Inport" name="c" port="2"/>
    <block type="Inport" name="ka" port="3"/>
    <block type="Mux" name="selv"/>
    <block type="Terminator" name="t"/>
    <block type="Gain" name="neg" k="-1"/>
    <block type="Outport" name="yc" port="1"/>
    <block type="Outport" name="yka" port="2"/>
    <block type="Outport" name="ac" port="3"/>
    <line from="c" to="yc"/>
    <line from="ka" to="neg"/>
    <line from="neg" to="yka"/>
    <line from="s" to="selv:1"/>
    <line from="c" to="selv:2"/>
    <line from="s" to="t"/>
    <line from="selv" to="ac"/>
  </subsystem>
  <block type="Mux" name="v3" inputs="3"/>
  <block type="Reshape" name="rs" dims="[1 3]"/>
  <block type="Constant" name="five" value="5"/>
  <block type="Constant" name="minus1" value="-1"/>
  <block type="Mux" name="m2"/>
  <block type="Assignment" name="as" indices="[3 1]"/>
  <block type="Assignment" name="as1" indices="[1 3]"/>
  <block type="Ramp" name="ri" initial="-0.5"/>
  <block type="IndexVector" name="iv"/>
  <block type="IndexVector" name="iv0" base="0"/>
  <block type="Outport" name="a" port="1"/>
  <block type="Outport" name="ia" port="2"/>
  <block type="Outport" name="l" port="3"/>
  <block type="Outport" name="y" port="4"/>
  <block type="Outport" name="bc" port="5"/>
  <block type="Outport" name="bka" port="6"/>
  <block type="Outport" name="bac" port="7"/>
  <block type="Outport" name="bb" port="8"/>
  <block type="Outport" name="rsy" port="9"/>
  <block type="Outport" name="asy" port="10"/>
  <block type="Outport" name="as1y" port="11"/>
  <block type="Outport" name="ivy" port="12"/>
  <block type="Outport" name="iv0y" port="13"/>
  <line from="s" to="ka"/>
  <line from="ka" to="a"/>
  <line from="ka" to="int_a"/>
  <line from="int_a" to="ia"/>
  <line from="r" to="l"/>
  <line from="st" to="sub:1"/>
  <line from="s" to="sub:2"/>
  <line from="sub" to="y"/>
  <line from="st" to="m:1"/>
  <line from="r" to="m:2"/>
  <line from="s" to="sub2:1"/>
  <line from="m" to="sub2:2"/>
  <line from="ka" to="sub2:3"/>
  <line from="sub2:1" to="bc"/>
  <line from="sub2:2" to="bka"/>
  <line from="sub2:3" to="bac"/>
  <line from="r" to="bb"/>
  <line from="s" to="v3:1"/>
  <line from="st" to="v3:2"/>
  <line from="r" to="v3:3"/>
  <line from="v3" to="rs"/>
  <line from="rs" to="rsy"/>
  <line from="ka" to="m2:1"/>
  <line from="five" to="m2:2"/>
  <line from="rs" to="as:1"/>
  <line from="m2" to="as:2"/>
  <line from="as" to="asy"/>
  <line from="v3" to="as1:1"/>
  <line from="minus1" to="as1:2"/>
  <line from="as1" to="as1y"/>
  <line from="ri" to="iv:1"/>
  <line from="v3" to="iv:2"/>
  <line from="iv" to="ivy"/>
  <line from="ri" to="iv0:1"/>
  <line from="v3" to="iv0:2"/>
  <line from="iv0" to="iv0y"/>
</diagram>
