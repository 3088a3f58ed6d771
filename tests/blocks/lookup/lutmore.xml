<?xml version="1.0" encoding="UTF-8"?>
<!--
  Prelookup, InterpolationUsingPrelookup, DirectLookupTable and
  LookupDynamic, for the golden trace test (lutmore.py computes the
  reference with NumPy and SciPy; its tables are the ones written
  here).  The inputs sweep every piece and leave each table on both
  sides: u1 = g*(t - 1.503), u2..u4 sines (lut2d and lutnd's).  Each
  d<D> is an InterpolationUsingPrelookup fed by Prelookups minus the
  LookupND linear of the same breakpoints and table, whose reference is
  0: the pair gives LookupND's result bit for bit.  ix and jx are the
  index inputs of the DirectLookupTables; the LookupDynamic's
  breakpoints move with wob; pc and mk are Lookup1D's pchip and makima
  (on every backend too); ldbad and ldbadx are LookupDynamics on
  breakpoints that repeat and fall (what docs/blocks.md says they give).
  The tunable g is the batch test's sweep;
  area integrates y_ip1x (a state for the batch target).
-->
<diagram name="lutmore">
  <solver method="rk4" step="0.01" stop="7"/>
  <param name="g" value="1"/>
  <block type="Ramp" name="ramp" initial="-1.503"/>
  <block type="Gain" name="u1" k="g"/>
  <block type="Sine" name="u2" amplitude="3" frequency="2.3" bias="2.1"/>
  <block type="Sine" name="u3" amplitude="2" frequency="1.1" bias="1.507"/>
  <block type="Sine" name="u4" amplitude="2" frequency="0.7" bias="1.493"/>
  <block type="Mux" name="u12"/>
  <block type="Prelookup" name="pre1" bp="[0 0.5 1.25 2 3 3.5 4]"/>
  <block type="Prelookup" name="pre1x" bp="[0 0.5 1.25 2 3 3.5 4]"
         extrap="linear"/>
  <block type="Prelookup" name="pre1v" bp="[0 0.5 1.25 2 3 3.5 4]"/>
  <block type="InterpolationUsingPrelookup" name="ip1" dims="1"
         table="[0.2 1.1 0.4 2.0 1.5 1.7 0.3]"/>
  <block type="InterpolationUsingPrelookup" name="ip1x" dims="1"
         table="[0.2 1.1 0.4 2.0 1.5 1.7 0.3]"/>
  <block type="InterpolationUsingPrelookup" name="ip1v" dims="1"
         table="[0.2 1.1 0.4 2.0 1.5 1.7 0.3]"/>
  <block type="LookupND" name="nd1" dims="1" bp1="[0 0.5 1.25 2 3 3.5 4]"
         table="[0.2 1.1 0.4 2.0 1.5 1.7 0.3]"/>
  <block type="LookupND" name="nd1x" dims="1" bp1="[0 0.5 1.25 2 3 3.5 4]"
         table="[0.2 1.1 0.4 2.0 1.5 1.7 0.3]" extrap="linear"/>
  <block type="Sum" name="d1" signs="+-"/>
  <block type="Sum" name="d1x" signs="+-"/>
  <block type="Prelookup" name="pre2a" bp="[-1 0 0.7 1.5 2.5 4]"
         extrap="linear"/>
  <block type="Prelookup" name="pre2b" bp="[0 1 1.8 3 4.2]" extrap="linear"/>
  <block type="InterpolationUsingPrelookup" name="ip2" dims="2"
         table="[-0.8415 -0.7436 -0.4373 0.1248 0.4044; 0.0 0.0 0.0 0.0 0.0; 0.6442 0.5627 0.323 -0.1152 -0.3372; 0.9975 0.9129 0.5751 -0.0536 -0.3473; 0.5985 0.7077 0.633 0.4479 0.4636; -0.7568 -0.1788 0.4886 1.5821 2.4215]"/>
  <block type="LookupND" name="nd2" dims="2" bp1="[-1 0 0.7 1.5 2.5 4]"
         bp2="[0 1 1.8 3 4.2]"
         table="[-0.8415 -0.7436 -0.4373 0.1248 0.4044; 0.0 0.0 0.0 0.0 0.0; 0.6442 0.5627 0.323 -0.1152 -0.3372; 0.9975 0.9129 0.5751 -0.0536 -0.3473; 0.5985 0.7077 0.633 0.4479 0.4636; -0.7568 -0.1788 0.4886 1.5821 2.4215]"
         extrap="linear"/>
  <block type="Sum" name="d2" signs="+-"/>
  <block type="Prelookup" name="pre3a" bp="[0 1 2 3.5]"/>
  <block type="Prelookup" name="pre3b" bp="[-1 0 1 2]"/>
  <block type="Prelookup" name="pre3c" bp="[0 0.5 1 2 3]"/>
  <block type="InterpolationUsingPrelookup" name="ip3" dims="3"
         table="[0.8253 0.8328 0.8553 0.9453 1.0953; 1.0 1.0075 1.03 1.12 1.27; 0.8253 0.8328 0.8553 0.9453 1.0953; 0.3624 0.3699 0.3924 0.4824 0.6324; 1.8319 1.8394 1.8619 1.9519 2.1019; 2.0415 2.049 2.0715 2.1615 2.3115; 1.8319 1.8394 1.8619 1.9519 2.1019; 1.2763 1.2838 1.3063 1.3963 1.5463; 2.0648 2.0723 2.0948 2.1848 2.3348; 2.3093 2.3168 2.3393 2.4293 2.5793; 2.0648 2.0723 2.0948 2.1848 2.3348; 1.4166 1.4241 1.4466 1.5366 1.6866; 1.0523 1.0598 1.0823 1.1723 1.3223; 1.3492 1.3567 1.3792 1.4692 1.6192; 1.0523 1.0598 1.0823 1.1723 1.3223; 0.2652 0.2727 0.2952 0.3852 0.5352]"
         size="[4 4 5]"/>
  <block type="LookupND" name="nd3" dims="3" bp1="[0 1 2 3.5]" bp2="[-1 0 1 2]"
         bp3="[0 0.5 1 2 3]"
         table="[0.8253 0.8328 0.8553 0.9453 1.0953; 1.0 1.0075 1.03 1.12 1.27; 0.8253 0.8328 0.8553 0.9453 1.0953; 0.3624 0.3699 0.3924 0.4824 0.6324; 1.8319 1.8394 1.8619 1.9519 2.1019; 2.0415 2.049 2.0715 2.1615 2.3115; 1.8319 1.8394 1.8619 1.9519 2.1019; 1.2763 1.2838 1.3063 1.3963 1.5463; 2.0648 2.0723 2.0948 2.1848 2.3348; 2.3093 2.3168 2.3393 2.4293 2.5793; 2.0648 2.0723 2.0948 2.1848 2.3348; 1.4166 1.4241 1.4466 1.5366 1.6866; 1.0523 1.0598 1.0823 1.1723 1.3223; 1.3492 1.3567 1.3792 1.4692 1.6192; 1.0523 1.0598 1.0823 1.1723 1.3223; 0.2652 0.2727 0.2952 0.3852 0.5352]"/>
  <block type="Sum" name="d3" signs="+-"/>
  <block type="Prelookup" name="pre4a" bp="[0 1 2]" extrap="linear"/>
  <block type="Prelookup" name="pre4b" bp="[-1 0 1.5]" extrap="linear"/>
  <block type="Prelookup" name="pre4c" bp="[0 1 2]" extrap="linear"/>
  <block type="Prelookup" name="pre4d" bp="[0 2 3]" extrap="linear"/>
  <block type="InterpolationUsingPrelookup" name="ip4" dims="4"
         table="[0.8253 1.0653 1.3653; 0.8553 1.0953 1.3953; 0.9453 1.1853 1.4853; 1.0 1.24 1.54; 1.03 1.27 1.57; 1.12 1.36 1.66; 0.6216 0.8616 1.1616; 0.6516 0.8916 1.1916; 0.7416 0.9816 1.2816; 1.8319 2.0719 2.3719; 1.8619 2.1019 2.4019; 1.9519 2.1919 2.4919; 2.0415 2.2815 2.5815; 2.0715 2.3115 2.6115; 2.1615 2.4015 2.7015; 1.5874 1.8274 2.1274; 1.6174 1.8574 2.1574; 1.7074 1.9474 2.2474; 2.0648 2.3048 2.6048; 2.0948 2.3348 2.6348; 2.1848 2.4248 2.7248; 2.3093 2.5493 2.8493; 2.3393 2.5793 2.8793; 2.4293 2.6693 2.9693; 1.7796 2.0196 2.3196; 1.8096 2.0496 2.3496; 1.8996 2.1396 2.4396]"
         size="[3 3 3 3]"/>
  <block type="LookupND" name="nd4" dims="4" bp1="[0 1 2]" bp2="[-1 0 1.5]"
         bp3="[0 1 2]" bp4="[0 2 3]"
         table="[0.8253 1.0653 1.3653; 0.8553 1.0953 1.3953; 0.9453 1.1853 1.4853; 1.0 1.24 1.54; 1.03 1.27 1.57; 1.12 1.36 1.66; 0.6216 0.8616 1.1616; 0.6516 0.8916 1.1916; 0.7416 0.9816 1.2816; 1.8319 2.0719 2.3719; 1.8619 2.1019 2.4019; 1.9519 2.1919 2.4919; 2.0415 2.2815 2.5815; 2.0715 2.3115 2.6115; 2.1615 2.4015 2.7015; 1.5874 1.8274 2.1274; 1.6174 1.8574 2.1574; 1.7074 1.9474 2.2474; 2.0648 2.3048 2.6048; 2.0948 2.3348 2.6348; 2.1848 2.4248 2.7248; 2.3093 2.5493 2.8493; 2.3393 2.5793 2.8793; 2.4293 2.6693 2.9693; 1.7796 2.0196 2.3196; 1.8096 2.0496 2.3496; 1.8996 2.1396 2.4396]"
         extrap="linear"/>
  <block type="Sum" name="d4" signs="+-"/>
  <block type="Ramp" name="ix" slope="1.3" initial="-1.503"/>
  <block type="Sine" name="jx" amplitude="3" frequency="1.7" bias="2.03"/>
  <block type="DirectLookupTable" name="dl1"
         table="[0.2 1.1 0.4 2.0 1.5 1.7 0.3]"/>
  <block type="DirectLookupTable" name="dl2" dims="2"
         table="[-0.8415 -0.7436 -0.4373 0.1248 0.4044; 0.0 0.0 0.0 0.0 0.0; 0.6442 0.5627 0.323 -0.1152 -0.3372; 0.9975 0.9129 0.5751 -0.0536 -0.3473; 0.5985 0.7077 0.633 0.4479 0.4636; -0.7568 -0.1788 0.4886 1.5821 2.4215]"/>
  <block type="DirectLookupTable" name="dlc" dims="2"
         table="[-0.8415 -0.7436 -0.4373 0.1248 0.4044; 0.0 0.0 0.0 0.0 0.0; 0.6442 0.5627 0.323 -0.1152 -0.3372; 0.9975 0.9129 0.5751 -0.0536 -0.3473; 0.5985 0.7077 0.633 0.4479 0.4636; -0.7568 -0.1788 0.4886 1.5821 2.4215]"
         output="column"/>
  <block type="Constant" name="bp0" value="[0 0.5 1.25 2 3 3.5 4]"/>
  <block type="Sine" name="wob" amplitude="0.2" frequency="0.9"/>
  <block type="Sum" name="bpdyn"/>
  <block type="Constant" name="tdyn" value="[0.2 1.1 0.4 2.0 1.5 1.7 0.3]"/>
  <block type="LookupDynamic" name="ld"/>
  <block type="LookupDynamic" name="ldx" extrap="linear"/>
  <block type="LookupDynamic" name="ldv"/>
  <block type="Lookup1D" name="pc" bp="[0 0.5 1.25 2 3 3.5 4]"
         table="[0.2 1.1 0.4 2.0 1.5 1.7 0.3]" interp="pchip" extrap="cubic"/>
  <block type="Lookup1D" name="mk" bp="[0 0.5 1.25 2 3 3.5 4]"
         table="[0.2 1.1 0.4 2.0 1.5 1.7 0.3]" interp="makima" extrap="constant"
         fill="-1"/>
  <block type="Constant" name="bpbad" value="[0 1 1 0.5 2 4]"/>
  <block type="Constant" name="tbad" value="[0 1 2 3 4 5]"/>
  <block type="LookupDynamic" name="ldbad"/>
  <block type="LookupDynamic" name="ldbadx" extrap="linear"/>
  <block type="Integrator" name="area"/>
  <block type="Outport" name="k1"/>
  <block type="Outport" name="f1"/>
  <block type="Outport" name="k1x"/>
  <block type="Outport" name="f1x"/>
  <block type="Outport" name="k1v"/>
  <block type="Outport" name="f1v"/>
  <block type="Outport" name="y_ip1"/>
  <block type="Outport" name="y_ip1x"/>
  <block type="Outport" name="y_ip1v"/>
  <block type="Outport" name="dd1"/>
  <block type="Outport" name="dd1x"/>
  <block type="Outport" name="y_ip2"/>
  <block type="Outport" name="dd2"/>
  <block type="Outport" name="y_ip3"/>
  <block type="Outport" name="dd3"/>
  <block type="Outport" name="y_ip4"/>
  <block type="Outport" name="dd4"/>
  <block type="Outport" name="y_dl1"/>
  <block type="Outport" name="y_dl2"/>
  <block type="Outport" name="y_dlc"/>
  <block type="Outport" name="y_ld"/>
  <block type="Outport" name="y_ldx"/>
  <block type="Outport" name="y_ldv"/>
  <block type="Outport" name="y_pc"/>
  <block type="Outport" name="y_mk"/>
  <block type="Outport" name="y_ldbad"/>
  <block type="Outport" name="y_ldbadx"/>
  <block type="Outport" name="y_area"/>
  <line from="ramp" to="u1"/>
  <line from="u1" to="u12:1"/>
  <line from="u2" to="u12:2"/>
  <line from="u1" to="pre1"/>
  <line from="u1" to="pre1x"/>
  <line from="u12" to="pre1v"/>
  <line from="pre1:1" to="ip1:1"/>
  <line from="pre1:2" to="ip1:2"/>
  <line from="pre1x:1" to="ip1x:1"/>
  <line from="pre1x:2" to="ip1x:2"/>
  <line from="pre1v:1" to="ip1v:1"/>
  <line from="pre1v:2" to="ip1v:2"/>
  <line from="u1" to="nd1"/>
  <line from="u1" to="nd1x"/>
  <line from="ip1" to="d1:1"/>
  <line from="nd1" to="d1:2"/>
  <line from="ip1x" to="d1x:1"/>
  <line from="nd1x" to="d1x:2"/>
  <line from="u1" to="pre2a"/>
  <line from="u2" to="pre2b"/>
  <line from="pre2a:1" to="ip2:1"/>
  <line from="pre2a:2" to="ip2:2"/>
  <line from="pre2b:1" to="ip2:3"/>
  <line from="pre2b:2" to="ip2:4"/>
  <line from="u1" to="nd2:1"/>
  <line from="u2" to="nd2:2"/>
  <line from="ip2" to="d2:1"/>
  <line from="nd2" to="d2:2"/>
  <line from="u1" to="pre3a"/>
  <line from="u2" to="pre3b"/>
  <line from="u3" to="pre3c"/>
  <line from="pre3a:1" to="ip3:1"/>
  <line from="pre3a:2" to="ip3:2"/>
  <line from="pre3b:1" to="ip3:3"/>
  <line from="pre3b:2" to="ip3:4"/>
  <line from="pre3c:1" to="ip3:5"/>
  <line from="pre3c:2" to="ip3:6"/>
  <line from="u1" to="nd3:1"/>
  <line from="u2" to="nd3:2"/>
  <line from="u3" to="nd3:3"/>
  <line from="ip3" to="d3:1"/>
  <line from="nd3" to="d3:2"/>
  <line from="u1" to="pre4a"/>
  <line from="u2" to="pre4b"/>
  <line from="u3" to="pre4c"/>
  <line from="u4" to="pre4d"/>
  <line from="pre4a:1" to="ip4:1"/>
  <line from="pre4a:2" to="ip4:2"/>
  <line from="pre4b:1" to="ip4:3"/>
  <line from="pre4b:2" to="ip4:4"/>
  <line from="pre4c:1" to="ip4:5"/>
  <line from="pre4c:2" to="ip4:6"/>
  <line from="pre4d:1" to="ip4:7"/>
  <line from="pre4d:2" to="ip4:8"/>
  <line from="u1" to="nd4:1"/>
  <line from="u2" to="nd4:2"/>
  <line from="u3" to="nd4:3"/>
  <line from="u4" to="nd4:4"/>
  <line from="ip4" to="d4:1"/>
  <line from="nd4" to="d4:2"/>
  <line from="ix" to="dl1"/>
  <line from="ix" to="dl2:1"/>
  <line from="jx" to="dl2:2"/>
  <line from="jx" to="dlc"/>
  <line from="bp0" to="bpdyn:1"/>
  <line from="wob" to="bpdyn:2"/>
  <line from="u1" to="ld:1"/>
  <line from="bpdyn" to="ld:2"/>
  <line from="tdyn" to="ld:3"/>
  <line from="u1" to="ldx:1"/>
  <line from="bpdyn" to="ldx:2"/>
  <line from="tdyn" to="ldx:3"/>
  <line from="u12" to="ldv:1"/>
  <line from="bpdyn" to="ldv:2"/>
  <line from="tdyn" to="ldv:3"/>
  <line from="u1" to="pc"/>
  <line from="u12" to="mk"/>
  <line from="u1" to="ldbad:1"/>
  <line from="bpbad" to="ldbad:2"/>
  <line from="tbad" to="ldbad:3"/>
  <line from="u1" to="ldbadx:1"/>
  <line from="bpbad" to="ldbadx:2"/>
  <line from="tbad" to="ldbadx:3"/>
  <line from="ip1x" to="area"/>
  <line from="pre1:1" to="k1"/>
  <line from="pre1:2" to="f1"/>
  <line from="pre1x:1" to="k1x"/>
  <line from="pre1x:2" to="f1x"/>
  <line from="pre1v:1" to="k1v"/>
  <line from="pre1v:2" to="f1v"/>
  <line from="ip1" to="y_ip1"/>
  <line from="ip1x" to="y_ip1x"/>
  <line from="ip1v" to="y_ip1v"/>
  <line from="d1" to="dd1"/>
  <line from="d1x" to="dd1x"/>
  <line from="ip2" to="y_ip2"/>
  <line from="d2" to="dd2"/>
  <line from="ip3" to="y_ip3"/>
  <line from="d3" to="dd3"/>
  <line from="ip4" to="y_ip4"/>
  <line from="d4" to="dd4"/>
  <line from="dl1" to="y_dl1"/>
  <line from="dl2" to="y_dl2"/>
  <line from="dlc" to="y_dlc"/>
  <line from="ld" to="y_ld"/>
  <line from="ldx" to="y_ldx"/>
  <line from="ldv" to="y_ldv"/>
  <line from="pc" to="y_pc"/>
  <line from="mk" to="y_mk"/>
  <line from="ldbad" to="y_ldbad"/>
  <line from="ldbadx" to="y_ldbadx"/>
  <line from="area" to="y_area"/>
</diagram>
