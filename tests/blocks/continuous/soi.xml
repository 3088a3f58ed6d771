<?xml version="1.0" encoding="UTF-8"?>
<!--
  SecondOrderIntegrator, for the golden trace test (soi_reference.py: the
  motions under a constant acceleration in closed form, piece by piece).
  h = 1/64 and u = g = -1: every motion is a polynomial of degree 2,
  which rk4 integrates exactly, and every limit is reached on the grid:
  soi_free falls from 1 freely; soi_ground from 9/8 onto xlower = 0 at
  t = 1.5, where it stops (x' set to 0); soi_term at the terminal speed
  dxlower = -0.5 from t = 0.5; soi_both first at that speed and then on
  the ground at t = 2.25; soi_up is thrown up at 2 against xupper = 1.5,
  reached at t = 1, where x' is set to 0 and it falls back.  The tunable
  g is the batch test's sweep.
-->
<diagram name="soi">
  <solver method="rk4" step="1/64" stop="4"/>
  <param name="g" value="-1"/>
  <block type="Constant" name="acc" value="g"/>
  <block type="SecondOrderIntegrator" name="soi_free" x0="1"/>
  <block type="SecondOrderIntegrator" name="soi_ground" x0="9/8" xlower="0"/>
  <block type="SecondOrderIntegrator" name="soi_term" x0="1" dxlower="-0.5"/>
  <block type="SecondOrderIntegrator" name="soi_both" x0="1" xlower="0" dxlower="-0.5"/>
  <block type="SecondOrderIntegrator" name="soi_up" dx0="2" xupper="1.5"/>
  <block type="Outport" name="soi_free_x"/>
  <block type="Outport" name="soi_free_dx"/>
  <block type="Outport" name="soi_ground_x"/>
  <block type="Outport" name="soi_ground_dx"/>
  <block type="Outport" name="soi_term_x"/>
  <block type="Outport" name="soi_term_dx"/>
  <block type="Outport" name="soi_both_x"/>
  <block type="Outport" name="soi_both_dx"/>
  <block type="Outport" name="soi_up_x"/>
  <block type="Outport" name="soi_up_dx"/>
  <line from="acc" to="soi_free"/>
  <line from="acc" to="soi_ground"/>
  <line from="acc" to="soi_term"/>
  <line from="acc" to="soi_both"/>
  <line from="acc" to="soi_up"/>
  <line from="soi_free:1" to="soi_free_x"/>
  <line from="soi_free:2" to="soi_free_dx"/>
  <line from="soi_ground:1" to="soi_ground_x"/>
  <line from="soi_ground:2" to="soi_ground_dx"/>
  <line from="soi_term:1" to="soi_term_x"/>
  <line from="soi_term:2" to="soi_term_dx"/>
  <line from="soi_both:1" to="soi_both_x"/>
  <line from="soi_both:2" to="soi_both_dx"/>
  <line from="soi_up:1" to="soi_up_x"/>
  <line from="soi_up:2" to="soi_up_dx"/>
</diagram>
