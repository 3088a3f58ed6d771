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
# against the CPU on a GPU (skipped without one).
if(TARGET brt_batch)
  set(_sweep "off=0:1:5")
  blockc_add_batch_model(NAME logic DIAGRAM logic.xml EXECUTABLE logic_batch_t)
  add_test(NAME batch_identical_logic
    COMMAND sh ${PROJECT_SOURCE_DIR}/tests/batch/identical.sh
            $<TARGET_FILE:logic> $<TARGET_FILE:logic_batch_t>
            "${_sweep}" "off=%s")
  if(CMAKE_CUDA_COMPILER)
    blockc_add_cuda_model(NAME logic DIAGRAM logic.xml EXECUTABLE logic_cuda_t)
    add_test(NAME cuda_check_logic
      COMMAND sh ${PROJECT_SOURCE_DIR}/tests/batch/cuda_check.sh
              $<TARGET_FILE:logic_cuda_t> "${_sweep}")
    set_tests_properties(cuda_check_logic PROPERTIES SKIP_RETURN_CODE 77)
  endif()
endif()

# The MPI target over 2 ranks that blockc chooses: exact coupling is the
# single process byte for byte (tests/mpi/exact.sh).
if(TARGET brt_mpi)
  blockc_add_mpi_model(NAME logic DIAGRAM logic.xml RANKS 2
    EXECUTABLE logic_auto2)
  add_test(NAME mpi_exact_logic_auto2
    COMMAND sh ${PROJECT_SOURCE_DIR}/tests/mpi/exact.sh
            $<TARGET_FILE:logic> $<TARGET_FILE:logic_auto2> 2)
  set_tests_properties(mpi_exact_logic_auto2 PROPERTIES RUN_SERIAL TRUE)
endif()
