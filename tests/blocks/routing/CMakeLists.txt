# The signal-routing blocks of blockc/blocks/blocks_routing.c, which
# elaborate.c resolves into lines: a golden trace against NumPy
# (reference.py, which made routing.csv); the generated C of every
# backend against that of the same diagram drawn with lines
# (routing_same.sh: byte for byte but for file names and the structure
# hash); and the other backends against the single process, bit for bit.
#
# rtol 1e-9 of each column's largest value, atol 0: the routed signals are
# exact but for sin's last ulp, the integral ia carries rk4's error
# (measured: see the commit).
set(_golden ${CMAKE_CURRENT_SOURCE_DIR}/../golden.sh)
blockc_add_model(NAME routing DIAGRAM routing.xml)
add_test(NAME blocks_routing
  COMMAND sh ${_golden} $<TARGET_FILE:routing> $<TARGET_FILE:tracecmp>
          ${CMAKE_CURRENT_SOURCE_DIR}/routing.csv 1e-9 0)
add_test(NAME blocks_routing_same
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/routing_same.sh
          $<TARGET_FILE:blockc> ${CMAKE_CURRENT_SOURCE_DIR})

# The batch target: a sweep of the gain k, every instance equal to the
# single process with that value (tests/batch); int_a gives the model the
# state the batch target needs.  With nvcc, the CUDA program of the same
# sweep checks itself against the CPU on a GPU (skipped without one); and
# over the 2 MPI ranks blockc chooses (block_backends, ../CMakeLists.txt).
block_backends(routing "k=-1:1:5" "k=%s")
