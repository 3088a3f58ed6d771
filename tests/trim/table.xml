<?xml version="1.0" encoding="UTF-8"?>
<!--
  A model whose only memory is a lookup table's search hint (a table of
  more than 16 breakpoints keeps the piece it found last), which trim and
  linearize must take as continuous: x' = F - f(x), f through 21 points
  of f(b) = b^2 on b = 0, 0.1, ..., 2 (linear between them).
  Trim (table.trim): x' = 0 at x = 1.25 gives F = f(1.25), halfway
  between f(1.2) = 1.44 and f(1.3) = 1.69: F = 1.565.  About it, the
  piece from 1.2 to 1.3 has slope (1.69 - 1.44)/0.1 = 2.5: A = -2.5.
-->
<diagram name="table">
  <solver method="rk4" step="0.01" stop="1"/>
  <param name="F" value="0"/>
  <param name="x0" value="0"/>
  <block type="Integrator" name="x" ic="x0"/>
  <block type="Lookup1D" name="f"
         bp="[0 0.1 0.2 0.3 0.4 0.5 0.6 0.7 0.8 0.9 1 1.1 1.2 1.3 1.4 1.5 1.6 1.7 1.8 1.9 2]"
         table="[0.0 0.01 0.04 0.09 0.16 0.25 0.36 0.49 0.64 0.81 1.0 1.21 1.44 1.69 1.96 2.25 2.56 2.89 3.24 3.61 4.0]"/>
  <block type="Constant" name="push" value="F"/>
  <block type="Sum" name="net" signs="+-"/>
  <block type="Outport" name="position"/>
  <line from="push" to="net:1"/>
  <line from="f" to="net:2"/>
  <line from="net" to="x"/>
  <line from="x" to="f"/>
  <line from="x" to="position"/>
</diagram>
