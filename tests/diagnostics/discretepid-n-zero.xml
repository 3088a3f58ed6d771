<!-- A DiscretePID whose derivative filter coefficient N is 0. -->
<diagram name="m">
  <solver method="rk4" step="0.01" stop="1"/>
  <block type="Sine" name="r"/>
  <block type="DiscretePID" name="c" sample="0.05" D="1" N="0"/>
  <block type="Outport" name="y"/>
  <line from="r" to="c"/>
  <line from="c" to="y"/>
</diagram>
