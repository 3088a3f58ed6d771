<!-- A DiscretePID whose lower output limit is above its upper one. -->
<diagram name="m">
  <solver method="rk4" step="0.01" stop="1"/>
  <block type="Sine" name="r"/>
  <block type="DiscretePID" name="c" sample="0.05" upper="-1" lower="1"/>
  <block type="Outport" name="y"/>
  <line from="r" to="c"/>
  <line from="c" to="y"/>
</diagram>
