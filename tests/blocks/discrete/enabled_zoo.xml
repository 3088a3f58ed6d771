<!--
  Enabled subsystems (states and outputs held; states and outputs reset)
  and a triggered one (either edge) under a sine: the instructor
  station's freeze, and events.  The reference, enabled_zoo_ref.csv, comes
  from enabled_zoo_ref.py (the semantics in NumPy, step by step).
-->
<diagram name="enabled_zoo">
  <solver method="rk4" step="0.01" stop="3"/>
  <param name="rate" value="1"/>
  <block type="Constant" name="one" value="rate"/>
  <block type="Sine" name="gate" frequency="2"/>
  <subsystem name="held">
    <block type="Inport" name="u" port="1"/>
    <block type="EnablePort" name="en"/>
    <block type="Integrator" name="x"/>
    <block type="UnitDelay" name="d" sample="0.1"/>
    <block type="Outport" name="y" port="1"/>
    <block type="Outport" name="yd" port="2"/>
    <line from="u" to="x"/>
    <line from="x" to="y"/>
    <line from="x" to="d"/>
    <line from="d" to="yd"/>
  </subsystem>
  <subsystem name="reset">
    <block type="Inport" name="u" port="1"/>
    <block type="EnablePort" name="en" states="reset" outputs="reset"/>
    <block type="Integrator" name="x" ic="0.5"/>
    <block type="Outport" name="y" port="1"/>
    <line from="u" to="x"/>
    <line from="x" to="y"/>
  </subsystem>
  <subsystem name="count">
    <block type="Inport" name="u" port="1"/>
    <block type="TriggerPort" name="tr" edge="either"/>
    <block type="Sum" name="s" signs="++"/>
    <block type="UnitDelay" name="d"/>
    <block type="Outport" name="n" port="1"/>
    <line from="u" to="s:1"/>
    <line from="d" to="s:2"/>
    <line from="s" to="d"/>
    <line from="s" to="n"/>
  </subsystem>
  <block type="Mux" name="all" inputs="4"/>
  <block type="Outport" name="y"/>
  <line from="one" to="held:1"/>
  <line from="gate" to="held:2"/>
  <line from="one" to="reset:1"/>
  <line from="gate" to="reset:2"/>
  <line from="one" to="count:1"/>
  <line from="gate" to="count:2"/>
  <line from="held:1" to="all:1"/>
  <line from="held:2" to="all:2"/>
  <line from="reset" to="all:3"/>
  <line from="count" to="all:4"/>
  <line from="all" to="y"/>
</diagram>
