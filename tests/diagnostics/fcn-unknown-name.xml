<!-- An Fcn expression that uses a name that is no param. -->
<diagram name="m">
  <param name="gain" value="2"/>
  <block type="Clock" name="c"/>
  <block type="Fcn" name="f" expr="gain*sin(u) + offset"/>
  <block type="Outport" name="y"/>
  <line from="c" to="f"/>
  <line from="f" to="y"/>
</diagram>
