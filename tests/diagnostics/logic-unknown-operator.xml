<!-- Logic operators are upper case words. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Logic" name="lg" operator="and"/>
  <block type="Outport" name="y"/>
  <line from="c" to="lg:1"/>
  <line from="c" to="lg:2"/>
  <line from="lg" to="y"/>
</diagram>
