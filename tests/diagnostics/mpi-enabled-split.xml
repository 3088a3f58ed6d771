<!-- An enabled subsystem whose blocks sit on two ranks. -->
<diagram name="m">
  <block type="Sine" name="s"/>
  <subsystem name="sub">
    <block type="Inport" name="u" port="1"/>
    <block type="EnablePort" name="en"/>
    <block type="Gain" name="g" k="2" partition="1"/>
    <block type="Outport" name="y" port="1"/>
    <line from="u" to="g"/>
    <line from="g" to="y"/>
  </subsystem>
  <block type="Outport" name="y"/>
  <line from="s" to="sub:1"/>
  <line from="s" to="sub:2"/>
  <line from="sub" to="y"/>
</diagram>
