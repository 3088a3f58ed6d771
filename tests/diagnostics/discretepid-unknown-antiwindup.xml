<!-- A DiscretePID with an anti-windup method it does not know. -->
<diagram name="m">
  <solver method="rk4" step="0.01" stop="1"/>
  <block type="Sine" name="r"/>
  <block type="DiscretePID" name="c" sample="0.05" antiwindup="none"/>
  <block type="Outport" name="y"/>
  <line from="r" to="c"/>
  <line from="c" to="y"/>
</diagram>
