<?xml version="1.0" encoding="UTF-8"?>
<!--
  The Atmosphere block in both units, at heights read from a CSV file
  (make_refs.py writes three: the standard's table altitudes, NASA's
  check-case altitudes in feet, a sweep through every layer and beyond
  both ends).  Every output is compared as its logarithm, so that the
  test's absolute tolerance is a relative one for each quantity at
  every altitude.  One row per second, held; each test sets its own stop time.
-->
<diagram name="env_atmos">
  <solver method="rk4" step="1" stop="1"/>
  <block type="Inport" name="z_m"/>
  <block type="Inport" name="z_ft"/>
  <block type="Atmosphere" name="si"/>
  <block type="Atmosphere" name="en" units="english"/>
  <block type="Math" name="ln_T_si" function="log"/>
  <block type="Math" name="ln_p_si" function="log"/>
  <block type="Math" name="ln_rho_si" function="log"/>
  <block type="Math" name="ln_a_si" function="log"/>
  <block type="Math" name="ln_T_en" function="log"/>
  <block type="Math" name="ln_p_en" function="log"/>
  <block type="Math" name="ln_rho_en" function="log"/>
  <block type="Math" name="ln_a_en" function="log"/>
  <block type="Outport" name="lnT_K"/>
  <block type="Outport" name="lnp_Pa"/>
  <block type="Outport" name="lnrho_kg_m3"/>
  <block type="Outport" name="lna_m_s"/>
  <block type="Outport" name="lnT_dgR"/>
  <block type="Outport" name="lnp_lbf_ft2"/>
  <block type="Outport" name="lnrho_slug_ft3"/>
  <block type="Outport" name="lna_ft_s"/>
  <line from="z_m" to="si"/>
  <line from="z_ft" to="en"/>
  <line from="si:1" to="ln_T_si"/>
  <line from="ln_T_si" to="lnT_K"/>
  <line from="si:2" to="ln_p_si"/>
  <line from="ln_p_si" to="lnp_Pa"/>
  <line from="si:3" to="ln_rho_si"/>
  <line from="ln_rho_si" to="lnrho_kg_m3"/>
  <line from="si:4" to="ln_a_si"/>
  <line from="ln_a_si" to="lna_m_s"/>
  <line from="en:1" to="ln_T_en"/>
  <line from="ln_T_en" to="lnT_dgR"/>
  <line from="en:2" to="ln_p_en"/>
  <line from="ln_p_en" to="lnp_lbf_ft2"/>
  <line from="en:3" to="ln_rho_en"/>
  <line from="ln_rho_en" to="lnrho_slug_ft3"/>
  <line from="en:4" to="ln_a_en"/>
  <line from="ln_a_en" to="lna_ft_s"/>
</diagram>
