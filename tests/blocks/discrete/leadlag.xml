<?xml version="1.0" encoding="UTF-8"?>
<!--
  LeadLag, for the golden trace test (leadlag_ref.py:
  scipy.signal.lfilter of the sampled inputs).  h = 0.01, the blocks at
  T = 0.05, their outputs held between hits.  ll_lead: zero 0.9, pole
  0.5, gain 2 on sin 3t; ll_lag: zero 0.3, pole 0.95, gain 0.5; ll_vec:
  the defaults on [sin 3t; 1] (the unit step from t = 0); ll_zero: gain
  0 (no feedthrough, y = 0); ll_tun: the tunable gain g (the batch
  test's sweep) and pole -0.6.
-->
<diagram name="leadlag">
  <solver method="rk4" step="0.01" stop="2"/>
  <param name="g" value="1.5"/>
  <block type="Sine" name="u" frequency="3"/>
  <block type="Step" name="st" time="0"/>
  <block type="Mux" name="v"/>
  <block type="LeadLag" name="ll_lead" zero="0.9" pole="0.5" gain="2"
         sample="0.05"/>
  <block type="LeadLag" name="ll_lag" zero="0.3" pole="0.95" gain="0.5"
         sample="0.05"/>
  <block type="LeadLag" name="ll_vec" sample="0.05"/>
  <block type="LeadLag" name="ll_zero" gain="0" sample="0.05"/>
  <block type="LeadLag" name="ll_tun" pole="-0.6" gain="g" sample="0.05"/>
  <block type="Outport" name="ll_lead_out"/>
  <block type="Outport" name="ll_lag_out"/>
  <block type="Outport" name="ll_vec_out"/>
  <block type="Outport" name="ll_zero_out"/>
  <block type="Outport" name="ll_tun_out"/>
  <line from="u" to="v:1"/>
  <line from="st" to="v:2"/>
  <line from="u" to="ll_lead"/>
  <line from="u" to="ll_lag"/>
  <line from="v" to="ll_vec"/>
  <line from="u" to="ll_zero"/>
  <line from="u" to="ll_tun"/>
  <line from="ll_lead" to="ll_lead_out"/>
  <line from="ll_lag" to="ll_lag_out"/>
  <line from="ll_vec" to="ll_vec_out"/>
  <line from="ll_zero" to="ll_zero_out"/>
  <line from="ll_tun" to="ll_tun_out"/>
</diagram>
