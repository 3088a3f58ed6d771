<!-- An input index is structure: a tunable parameter cannot be one. -->
<diagram name="m">
  <param name="n" value="2"/>
  <block type="Constant" name="v" value="[1 2]"/>
  <block type="Fcn" name="f" expr="u[1] + u[n]"/>
  <block type="Outport" name="y"/>
  <line from="v" to="f"/>
  <line from="f" to="y"/>
</diagram>
