# The blocks of blockc/blocks/blocks_math.c: golden traces against NumPy
# (reference.py, which made the CSVs beside it), and the other backends
# against the single process, bit for bit.
#
# rtol 1e-15 of each column's largest value, atol 0: every block's value
# is computed here and in NumPy by the same IEEE operations on exact
# binary fractions of the grid times, so the traces agree to the bit
# (measured); only the integrated column differs, by an ulp of rk4's
# rounding (3.5e-18).
set(_golden ${CMAKE_CURRENT_SOURCE_DIR}/../golden.sh)
foreach(m math_ops math_compare math_route)
  blockc_add_model(NAME ${m} DIAGRAM ${m}.xml)
  add_test(NAME blocks_${m}
    COMMAND sh ${_golden} $<TARGET_FILE:${m}> $<TARGET_FILE:tracecmp>
            ${CMAKE_CURRENT_SOURCE_DIR}/${m}.csv 1e-15 0)
endforeach()
# PulseGenerator: the reference decides the edges in exact rationals
# (the C code in doubles, to 1e-9 of a period), so the pulses agree
# exactly; the integral of the pulse is summed differently by rk4 and
# NumPy (measured: 8.9e-16), hence rtol 1e-12.
blockc_add_model(NAME math_pulse DIAGRAM math_pulse.xml)
add_test(NAME blocks_math_pulse
  COMMAND sh ${_golden} $<TARGET_FILE:math_pulse> $<TARGET_FILE:tracecmp>
          ${CMAKE_CURRENT_SOURCE_DIR}/math_pulse.csv 1e-12 0)

# The batch target: a sweep of each diagram's tunable parameter, every
# instance equal to the single process with that value (tests/batch);
# each diagram integrates a signal because the batch target does not take
# a model without states.  math_compare's thr stays >= 0: its IntervalTest
# it_tun is [-thr, thr), whose bounds the run checks (a negative thr is
# refused, as it must be).  With nvcc, the CUDA program of the same sweep
# checks itself against the CPU on a GPU (skipped without one); and over the 2 MPI ranks blockc chooses
# (block_backends, ../CMakeLists.txt).
block_backends(math_ops "k=0.5:1:3" "k=%s")
block_backends(math_compare "thr=0.25:0.5:5" "thr=%s")
block_backends(math_route "k=0.5:1:3" "k=%s")
block_backends(math_pulse "amp=0.5:1:3" "amp=%s")
