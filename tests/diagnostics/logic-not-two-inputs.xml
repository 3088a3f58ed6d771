<!-- NOT negates one input; inputs="2" gives it two. -->
<diagram name="m">
  <block type="Clock" name="c"/>
  <block type="Logic" name="lg" operator="NOT" inputs="2"/>
  <block type="Outport" name="y"/>
  <line from="c" to="lg:1"/>
  <line from="c" to="lg:2"/>
  <line from="lg" to="y"/>
</diagram>
