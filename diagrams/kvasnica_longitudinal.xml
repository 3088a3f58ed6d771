<?xml version="1.0" encoding="UTF-8"?>
<!--
  Two-parameter longitudinal model of an aircraft: the increments of speed
  (dV, m/s) and of angle of attack (dalpha, rad) in response to unit steps
  of the throttle (fuel supply, delta_M) and of the elevator (delta_V).

  Source: P. Kvasnica, "Simulation of a Mathematical Model of an Aircraft
  Using Parallel Techniques (MPI and GPU)", in Aeronautics - New Advances,
  IntechOpen, 2022, doi:10.5772/intechopen.105538, eqs. (17)-(32):

    dV(s)     = G_V/M(s) delta_M(s) + G_V/V(s) delta_V(s)       (17)
    dalpha(s) = G_a/M(s) delta_M(s) + G_a/V(s) delta_V(s)       (23)

  with the common denominator
    s^4 + 1.1338 s^3 + 62.7975 s^2 + 28.6585 s + 4.09291       (21)
  and the numerators
    G_V/M:  5 (s^3 + 1.12 s^2 + 62.782 s + 25.32)              (21)
    G_V/V:  -0.11 (9.81 s + 620.973) - 0.42 (9.81 s - 10.006)  (22)
    G_a/M:  5 (-0.002 s^2 - 0.252 s - 0.1)                      (27)
    G_a/V:  0.11 (s^3 + 0.886 s^2 + 0.0124 s - 2.453)
            - 0.42 (s^2 + 0.414 s + 0.025)                      (28)

  The text of the paper lost the signs in eqs. (22), (27) and (28) (and in
  their repeats (19), (24), (25), (30)-(32)); the reading above is the one
  that reproduces the signs and magnitudes of the paper's results for unit
  steps over 30 s (section 5.1.4: 31.0192 m/s, -15.6142 m/s, -0.1237 rad,
  -0.0714 rad).  The steady-state gains of this reading are 30.93 m/s,
  -15.66 m/s, -0.1222 rad and -0.0685 rad.  Eq. (27) prints 0.2518 where
  eqs. (24) and (30) print 0.252; this file uses 0.252.

  The numerator vectors are padded with leading zeros so that they can be
  added; blockc ignores leading zeros of a numerator.

  Partitioned as in the paper's MPI version (section 4): rank 0 is the
  central node (the inputs, the sums, the outputs), ranks 1 to 4 compute
  one transfer function each.  The MPI target uses the partition
  attributes; the single-process build ignores them.
-->
<diagram name="kvasnica_longitudinal">
  <solver method="rk4" step="0.01" stop="30"/>
  <param name="den" value="[1 1.1338 62.7975 28.6585 4.09291]"/>
  <block type="Step" name="throttle" time="0" after="1"/>
  <block type="Step" name="elevator" time="0" after="1"/>
  <block type="TransferFcn" name="V_throttle" num="5*[1 1.12 62.782 25.32]"
         den="den" partition="1"/>
  <block type="TransferFcn" name="V_elevator"
         num="-0.11*[0 0 9.81 620.973] - 0.42*[0 0 9.81 -10.006]" den="den"
         partition="2"/>
  <block type="TransferFcn" name="alpha_throttle" num="5*[0 -0.002 -0.252 -0.1]"
         den="den" partition="3"/>
  <block type="TransferFcn" name="alpha_elevator"
         num="0.11*[1 0.886 0.0124 -2.453] - 0.42*[0 1 0.414 0.025]" den="den"
         partition="4"/>
  <block type="Sum" name="sum_V" signs="++"/>
  <block type="Sum" name="sum_alpha" signs="++"/>
  <block type="Outport" name="V_from_throttle"/>
  <block type="Outport" name="V_from_elevator"/>
  <block type="Outport" name="alpha_from_throttle"/>
  <block type="Outport" name="alpha_from_elevator"/>
  <block type="Outport" name="dV"/>
  <block type="Outport" name="dalpha"/>
  <line from="throttle" to="V_throttle"/>
  <line from="throttle" to="alpha_throttle"/>
  <line from="elevator" to="V_elevator"/>
  <line from="elevator" to="alpha_elevator"/>
  <line from="V_throttle" to="sum_V:1"/>
  <line from="V_elevator" to="sum_V:2"/>
  <line from="alpha_throttle" to="sum_alpha:1"/>
  <line from="alpha_elevator" to="sum_alpha:2"/>
  <line from="V_throttle" to="V_from_throttle"/>
  <line from="V_elevator" to="V_from_elevator"/>
  <line from="alpha_throttle" to="alpha_from_throttle"/>
  <line from="alpha_elevator" to="alpha_from_elevator"/>
  <line from="sum_V" to="dV"/>
  <line from="sum_alpha" to="dalpha"/>
</diagram>
