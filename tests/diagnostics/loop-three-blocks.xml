<!-- A loop through a Sum, a Gain inside a subsystem and a biproper
     TransferFcn, which has feedthrough. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Sum" name="s" signs="+-"/>
  <subsystem name="ctl">
    <block type="Inport" name="e"/>
    <block type="Gain" name="kp" k="2"/>
    <block type="Outport" name="u"/>
    <line from="e" to="kp"/>
    <line from="kp" to="u"/>
  </subsystem>
  <block type="TransferFcn" name="lead" num="[1 2]" den="[1 1]"/>
  <block type="Outport" name="y"/>
  <line from="c" to="s:1"/>
  <line from="s" to="ctl"/>
  <line from="ctl" to="lead"/>
  <line from="lead" to="s:2"/>
  <line from="lead" to="y"/>
</diagram>
