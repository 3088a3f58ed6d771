<?xml version="1.0" encoding="UTF-8"?>
<!-- AlgebraicConstraint is a known type that blockc refuses (no DAE
     solver): z such that z^2 - 2 = 0. -->
<diagram name="m">
  <block type="AlgebraicConstraint" name="z"/>
  <block type="Fcn" name="f" expr="u^2 - 2"/>
  <block type="Outport" name="y" port="1"/>
  <line from="z" to="f"/>
  <line from="f" to="z"/>
  <line from="z" to="y"/>
</diagram>
