<!-- icsource is internal or external. -->
<diagram name="m">
  <block type="Sine" name="s"/>
  <block type="Integrator" name="i" icsource="port"/>
  <block type="Outport" name="y"/>
  <line from="s" to="i"/>
  <line from="i" to="y"/>
</diagram>
