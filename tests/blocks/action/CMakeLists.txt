# The blocks of blockc/blocks/blocks_action.c (If, SwitchCase, Merge) and
# the ActionPort: action.xml's golden trace against reference.py (the
# semantics of docs/blocks.md in NumPy, step by step), and the other
# backends against the single process, bit for bit.
#
# rtol 1e-12 of each column's largest value, atol 0: the choices, gains,
# constants and the resetting integrator of 1 are exact binary
# fractions; the integrator of the sine sums the same rk4 stages as
# reference.py in another order (measured: 4.4e-16, the sine's last bit).
set(_golden ${CMAKE_CURRENT_SOURCE_DIR}/../golden.sh)
blockc_add_model(NAME action DIAGRAM action.xml)
add_test(NAME blocks_action
  COMMAND sh ${_golden} $<TARGET_FILE:action> $<TARGET_FILE:tracecmp>
          ${CMAKE_CURRENT_SOURCE_DIR}/action.csv 1e-12 0)
# The batch target over a sweep of k (the If's gain subsystem), every
# instance equal to the single process with that value; with nvcc the
# CUDA program of the same sweep; and the 2 MPI ranks blockc chooses
# (block_backends, ../CMakeLists.txt).
block_backends(action "k=-1:3:5" "k=%s")

# action_nested.xml: action subsystems inside one (a SwitchCase over three
# constants, merged, 2-wide), a UnitDelay in an action subsystem, an If
# with else="no" so that the outer Merge holds.  action_nested_reference.py
# (NumPy, step by step); every value is an exact binary fraction, and
# the trace equals the reference to the bit (atol and rtol 0).
blockc_add_model(NAME action_nested DIAGRAM action_nested.xml)
add_test(NAME blocks_action_nested
  COMMAND sh ${_golden} $<TARGET_FILE:action_nested> $<TARGET_FILE:tracecmp>
          ${CMAKE_CURRENT_SOURCE_DIR}/action_nested.csv 0 0)
block_backends(action_nested "g=-1:1:3" "g=%s")
# ... and over the 2 ranks of its partition attributes, the If on rank 1
# and the Merge and subsystem a on rank 0: the action signals cross.
if(TARGET brt_mpi)
  blockc_add_mpi_model(NAME action_nested DIAGRAM action_nested.xml
    EXECUTABLE action_nested_mpi)
  add_test(NAME mpi_exact_action_nested_parts
    COMMAND sh ${PROJECT_SOURCE_DIR}/tests/mpi/exact.sh
            $<TARGET_FILE:action_nested> $<TARGET_FILE:action_nested_mpi> 2)
  set_tests_properties(mpi_exact_action_nested_parts PROPERTIES RUN_SERIAL TRUE)
endif()
