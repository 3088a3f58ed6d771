<!-- u stands for the input only in an Fcn's expr: elsewhere it is a name
     like any other, here an unknown one. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Gain" name="g" k="u[1]"/>
  <block type="Outport" name="y"/>
  <line from="c" to="g"/>
  <line from="g" to="y"/>
</diagram>
