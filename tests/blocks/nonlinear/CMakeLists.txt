# The nonlinear and logic blocks (blockc/blocks/blocks_nonlinear.c): golden
# traces against NumPy (reference.py, which made nl_math.csv and
# nl_switch.csv), and the other backends against the single process,
# bit for bit.
#
# rtol 1e-12 of each column's largest value, atol 0: the C and NumPy
# values of the smooth functions differ only where NumPy's and glibc's
# exp, log, sin, ... round their last bit differently (measured: at most
# a few 1e-16 of the column's scale).  nl_switch is computed exactly in
# both, so its traces agree to the bit; the same tolerance is used.
set(_golden ${CMAKE_CURRENT_SOURCE_DIR}/../golden.sh)
foreach(m nl_math nl_switch)
  blockc_add_model(NAME ${m} DIAGRAM ${m}.xml)
  add_test(NAME blocks_${m}
    COMMAND sh ${_golden} $<TARGET_FILE:${m}> $<TARGET_FILE:tracecmp>
            ${CMAKE_CURRENT_SOURCE_DIR}/${m}.csv 1e-12 0)
endforeach()

# The batch target: a sweep of each diagram's tunable parameter, every
# instance equal to the single process with that value (tests/batch).
# Each diagram integrates one of its ramps (an exact column) because the
# batch target does not take a model without states; and
# with nvcc, the CUDA program of the same sweep, which must compile as
# C++ and checks itself against the CPU on a GPU (skipped without one); and over the 2 MPI ranks blockc chooses
# (block_backends, ../CMakeLists.txt).
block_backends(nl_math "k=0.5:1:3" "k=%s")
block_backends(nl_switch "thr=-1:1:5" "thr=%s")
