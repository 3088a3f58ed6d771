<!-- y = u - 2y with the Gain inside a subsystem: the algebraic loop
     crosses the subsystem's boundary twice. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Sum" name="s" signs="+-"/>
  <subsystem name="sub">
    <block type="Inport" name="u" port="1"/>
    <block type="Gain" name="g" k="2"/>
    <block type="Outport" name="v" port="1"/>
    <line from="u" to="g"/>
    <line from="g" to="v"/>
  </subsystem>
  <block type="Outport" name="y"/>
  <line from="c" to="s:1"/>
  <line from="sub" to="s:2"/>
  <line from="s" to="sub"/>
  <line from="s" to="y"/>
</diagram>
