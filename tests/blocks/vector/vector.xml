<?xml version="1.0" encoding="UTF-8"?>
<!--
  CrossProduct, QuatMultiply, QuatConjugate, QuatInverse, QuatNormalize
  and QuatModulus, for the golden trace test (reference.py: NumPy's cross,
  the Hamilton product in its vector form, norm by sqrt of the sum of
  squares).  h = 1/64; the inputs are ramps through binary fractions
  (x = t - 2, z = 1 - t/2) and constants, muxed into vectors a, b and
  quaternions q, r; q passes through 0 at no grid time, qz is 0 at
  t = 2 (its normalisation is NaN there, so only its modulus is traced).
  The tunable k is the batch test's sweep; int_mod integrates |q|.
-->
<diagram name="vector">
  <solver method="rk4" step="1/64" stop="4"/>
  <param name="k" value="0.75"/>
  <block type="Ramp" name="x" initial="-2"/>
  <block type="Ramp" name="z" initial="1" slope="-0.5"/>
  <block type="Constant" name="c" value="0.5"/>
  <block type="Constant" name="kc" value="k"/>
  <block type="Mux" name="a" inputs="3"/>
  <block type="Mux" name="b" inputs="3"/>
  <block type="Mux" name="q" inputs="4"/>
  <block type="Mux" name="r" inputs="4"/>
  <block type="Mux" name="qz" inputs="4"/>
  <block type="Constant" name="zero" value="0"/>
  <block type="CrossProduct" name="axb"/>
  <block type="CrossProduct" name="bxa"/>
  <block type="QuatMultiply" name="qr"/>
  <block type="QuatMultiply" name="rq"/>
  <block type="QuatConjugate" name="qc"/>
  <block type="QuatInverse" name="qi"/>
  <block type="QuatNormalize" name="qn"/>
  <block type="QuatModulus" name="qm"/>
  <block type="QuatModulus" name="qzm"/>
  <block type="Integrator" name="int_mod"/>
  <block type="Outport" name="axb_out"/>
  <block type="Outport" name="bxa_out"/>
  <block type="Outport" name="qr_out"/>
  <block type="Outport" name="rq_out"/>
  <block type="Outport" name="qc_out"/>
  <block type="Outport" name="qi_out"/>
  <block type="Outport" name="qn_out"/>
  <block type="Outport" name="qm_out"/>
  <block type="Outport" name="qzm_out"/>
  <block type="Outport" name="int_mod_out"/>
  <line from="x" to="a:1"/>
  <line from="z" to="a:2"/>
  <line from="c" to="a:3"/>
  <line from="z" to="b:1"/>
  <line from="kc" to="b:2"/>
  <line from="x" to="b:3"/>
  <line from="c" to="q:1"/>
  <line from="x" to="q:2"/>
  <line from="z" to="q:3"/>
  <line from="kc" to="q:4"/>
  <line from="z" to="r:1"/>
  <line from="c" to="r:2"/>
  <line from="kc" to="r:3"/>
  <line from="x" to="r:4"/>
  <line from="x" to="qz:1"/>
  <line from="zero" to="qz:2"/>
  <line from="zero" to="qz:3"/>
  <line from="zero" to="qz:4"/>
  <line from="a" to="axb:1"/>
  <line from="b" to="axb:2"/>
  <line from="b" to="bxa:1"/>
  <line from="a" to="bxa:2"/>
  <line from="q" to="qr:1"/>
  <line from="r" to="qr:2"/>
  <line from="r" to="rq:1"/>
  <line from="q" to="rq:2"/>
  <line from="q" to="qc"/>
  <line from="q" to="qi"/>
  <line from="q" to="qn"/>
  <line from="q" to="qm"/>
  <line from="qz" to="qzm"/>
  <line from="qm" to="int_mod"/>
  <line from="axb" to="axb_out"/>
  <line from="bxa" to="bxa_out"/>
  <line from="qr" to="qr_out"/>
  <line from="rq" to="rq_out"/>
  <line from="qc" to="qc_out"/>
  <line from="qi" to="qi_out"/>
  <line from="qn" to="qn_out"/>
  <line from="qm" to="qm_out"/>
  <line from="qzm" to="qzm_out"/>
  <line from="int_mod" to="int_mod_out"/>
</diagram>
