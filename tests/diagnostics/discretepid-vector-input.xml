<!-- A DiscretePID fed a vector: it is single-input. -->
<diagram name="m">
  <solver method="rk4" step="0.01" stop="1"/>
  <block type="Constant" name="r" value="[1 2]"/>
  <block type="DiscretePID" name="c" sample="0.05"/>
  <block type="Outport" name="y"/>
  <line from="r" to="c"/>
  <line from="c" to="y"/>
</diagram>
