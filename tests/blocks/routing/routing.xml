<?xml version="1.0" encoding="UTF-8"?>
<!--
  Goto and From, for the golden trace test (reference.py) and for the
  test that the generated step code equals that of routing_lines.xml,
  the same diagram drawn with lines.  h = 1/64.
  - a global Goto 'A' of the sine s at the root, read by a From at the
    root and by one two subsystems down (sub/inner);
  - a scoped Goto 'B' of sub's input (the step st), under sub's
    GotoTagVisibility 'B', read in sub/inner;
  - a local Goto 'L' in sub/inner read beside it, and a local Goto of the
    same tag 'L' at the root read there (each From sees its own).
  - buses: BusCreator bus1 of a = s, b = r and c = [st; r] (2 wide),
    nested as signal1 of outer (default names) beside signal2 = ka;
    outer goes through a global Goto 'BUS' and a From into subsystem
    sub2's Inport, where BusSelector sel picks signal1.c and signal2
    (one port each) and selv (outputmode vector) [signal1.a;
    signal1.c]; a Terminator reads the bus, and sub2's Outport bo hands
    it back to the root, whose BusSelector picks signal1.b.
  - Reshape rs of v3 = [s; st; r] (dims [1 3]); Assignment as puts
    [k s; 5] into elements 3 and 1 of it, as1 the scalar -1 into 1 and
    3 of v3; IndexVector iv (one-based) and iv0 (zero-based) pick an
    element of v3 by the ramp ri = t - 1/2, clamped at both ends.
  The tunable k is the batch test's sweep; int_a integrates From 'A'.
-->
<diagram name="routing">
  <solver method="rk4" step="1/64" stop="4"/>
  <param name="k" value="0.75"/>
  <block type="Sine" name="s" frequency="2"/>
  <block type="Step" name="st" time="1" after="3"/>
  <block type="Ramp" name="r" slope="0.5"/>
  <block type="Goto" name="goto_a" tag="A" visibility="global"/>
  <block type="From" name="from_a" tag="A"/>
  <block type="Gain" name="ka" k="k"/>
  <block type="Integrator" name="int_a"/>
  <block type="Goto" name="goto_l" tag="L"/>
  <block type="From" name="from_l" tag="L"/>
  <subsystem name="sub">
    <block type="Inport" name="u" port="1"/>
    <block type="GotoTagVisibility" name="vis_b" tag="B"/>
    <block type="Goto" name="goto_b" tag="B" visibility="scoped"/>
    <subsystem name="inner">
      <block type="From" name="from_a" tag="A"/>
      <block type="From" name="from_b" tag="B"/>
      <block type="Sum" name="sum"/>
      <block type="Goto" name="goto_l" tag="L"/>
      <block type="From" name="from_l" tag="L"/>
      <block type="Gain" name="twice" k="2"/>
      <block type="Outport" name="y" port="1"/>
      <line from="from_a" to="sum:1"/>
      <line from="from_b" to="sum:2"/>
      <line from="sum" to="goto_l"/>
      <line from="from_l" to="twice"/>
      <line from="twice" to="y"/>
    </subsystem>
    <block type="Outport" name="y" port="1"/>
    <line from="u" to="goto_b"/>
    <line from="inner" to="y"/>
  </subsystem>
  <block type="Mux" name="m"/>
  <block type="BusCreator" name="bus1" inputs="3" names="a b c"/>
  <block type="BusCreator" name="outer"/>
  <block type="Goto" name="goto_bus" tag="BUS" visibility="global"/>
  <block type="From" name="from_bus" tag="BUS"/>
  <subsystem name="sub2">
    <block type="Inport" name="u" port="1"/>
    <block type="BusSelector" name="sel" signals="signal1.c signal2"/>
    <block type="BusSelector" name="selv" signals="signal1.a signal1.c"
           outputmode="vector"/>
    <block type="Terminator" name="t"/>
    <block type="Gain" name="neg" k="-1"/>
    <block type="Outport" name="c" port="1"/>
    <block type="Outport" name="ka" port="2"/>
    <block type="Outport" name="ac" port="3"/>
    <block type="Outport" name="bo" port="4"/>
    <line from="u" to="sel"/>
    <line from="u" to="selv"/>
    <line from="u" to="t"/>
    <line from="u" to="bo"/>
    <line from="sel:1" to="c"/>
    <line from="sel:2" to="neg"/>
    <line from="neg" to="ka"/>
    <line from="selv" to="ac"/>
  </subsystem>
  <block type="BusSelector" name="pick_b" signals="signal1.b"/>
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
  <line from="s" to="goto_a"/>
  <line from="from_a" to="ka"/>
  <line from="ka" to="a"/>
  <line from="ka" to="int_a"/>
  <line from="int_a" to="ia"/>
  <line from="r" to="goto_l"/>
  <line from="from_l" to="l"/>
  <line from="st" to="sub:1"/>
  <line from="sub" to="y"/>
  <line from="st" to="m:1"/>
  <line from="r" to="m:2"/>
  <line from="s" to="bus1:1"/>
  <line from="r" to="bus1:2"/>
  <line from="m" to="bus1:3"/>
  <line from="bus1" to="outer:1"/>
  <line from="ka" to="outer:2"/>
  <line from="outer" to="goto_bus"/>
  <line from="from_bus" to="sub2:1"/>
  <line from="sub2:1" to="bc"/>
  <line from="sub2:2" to="bka"/>
  <line from="sub2:3" to="bac"/>
  <line from="sub2:4" to="pick_b"/>
  <line from="pick_b" to="bb"/>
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
