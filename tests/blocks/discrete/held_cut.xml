<?xml version="1.0" encoding="UTF-8"?>
<!--
  Memory on both sides of an MPI cut (tests/mpi/exact.sh checks the
  trace against the single process, byte for byte).  On rank 1 a
  ZeroOrderHold samples rank 0's sine; rank 0 integrates the held
  value, so the stages read rank 1's memory through the derivatives'
  exchange, and the sine does not cross there (a held block reads no
  input at the stages).  Rank 1 integrates the sine; rank 0's UnitDelay
  delays that integral, and rank 1's DiscreteIntegrator sums the
  delayed value: inputs of memory that cross in the update.
-->
<diagram name="held_cut">
  <solver method="rk4" step="0.01" stop="2"/>
  <block type="Sine" name="s" frequency="2"/>
  <block type="ZeroOrderHold" name="zoh" sample="0.05" partition="1"/>
  <block type="Integrator" name="i"/>
  <block type="Integrator" name="j" partition="1"/>
  <block type="UnitDelay" name="ud" ic="0.25" sample="0.1"/>
  <block type="DiscreteIntegrator" name="di" partition="1"/>
  <block type="Mux" name="all" inputs="5"/>
  <block type="Outport" name="y"/>
  <line from="s" to="zoh"/>
  <line from="s" to="j"/>
  <line from="zoh" to="i"/>
  <line from="j" to="ud"/>
  <line from="ud" to="di"/>
  <line from="zoh" to="all:1"/>
  <line from="i" to="all:2"/>
  <line from="j" to="all:3"/>
  <line from="ud" to="all:4"/>
  <line from="di" to="all:5"/>
  <line from="all" to="y"/>
</diagram>
