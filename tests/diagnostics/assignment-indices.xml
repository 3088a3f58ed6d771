<?xml version="1.0" encoding="UTF-8"?>
<!-- Parameters out of their domain: an index 0 (indices count from 1),
     an element named twice, an IndexVector base of 2, Reshape dims 1.5. -->
<diagram name="m">
  <block type="Assignment" name="a" indices="[0 1]"/>
  <block type="Assignment" name="b" indices="[2 2]"/>
  <block type="IndexVector" name="iv" base="2"/>
  <block type="Reshape" name="r" dims="[1.5 2]"/>
</diagram>
