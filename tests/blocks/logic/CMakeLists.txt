# The blocks of blockc/blocks/blocks_logic.c: a golden trace against
# NumPy (reference.py, which made logic.csv), and the other backends
# against the single process, bit for bit.
#
# rtol 1e-15 of each column's largest value, atol 0: the inputs are exact
# binary fractions of the grid times, every edge lies on the grid, and
# each output is one or two IEEE operations on them (measured: exact).
set(_golden ${CMAKE_CURRENT_SOURCE_DIR}/../golden.sh)
blockc_add_model(NAME logic DIAGRAM logic.xml)
add_test(NAME blocks_logic
  COMMAND sh ${_golden} $<TARGET_FILE:logic> $<TARGET_FILE:tracecmp>
          ${CMAKE_CURRENT_SOURCE_DIR}/logic.csv 1e-15 0)

# The batch target: a sweep of off (HitCrossing hc_tun's offset, Backlash
# bl_tun's width), every instance equal to the single process with that
# value (tests/batch); int_bl gives the model the state the batch target
# needs.  With nvcc, the CUDA program of the same sweep checks itself
# against the CPU on a GPU (skipped without one); and over the 2 MPI ranks blockc chooses
# (block_backends, ../CMakeLists.txt).
block_backends(logic "off=0:1:5" "off=%s")

# HitCrossing with locate="yes", against hitloc_ref.py (the documented
# line through the two samples, which it also checks against the sine's
# exact crossings, within the step's bound): rtol 1e-14 (measured
# 1.3e-17).
blockc_add_model(NAME hitloc DIAGRAM hitloc.xml)
add_test(NAME blocks_hitloc
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/../golden.sh $<TARGET_FILE:hitloc>
          $<TARGET_FILE:tracecmp> ${CMAKE_CURRENT_SOURCE_DIR}/hitloc.csv 1e-14 0)
block_backends(hitloc "g=0.5:2:4" "g=%s")
