<!-- A subsystem whose output feeds its own input through a Gain inside
     it: a self-loop of one block once flattened. -->
<diagram name="m">
  <subsystem name="sub">
    <block type="Inport" name="u" port="1"/>
    <block type="Gain" name="g" k="0.5"/>
    <block type="Outport" name="v" port="1"/>
    <line from="u" to="g"/>
    <line from="g" to="v"/>
  </subsystem>
  <block type="Outport" name="y"/>
  <line from="sub" to="sub"/>
  <line from="sub" to="y"/>
</diagram>
