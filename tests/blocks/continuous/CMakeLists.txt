# The blocks of blockc/blocks/blocks_continuous.c: a golden trace against
# SciPy and NumPy (reference.py, which made continuous.csv), and the
# other backends against the single process, bit for bit.
#
# rtol 2e-8 of each column's largest value, atol 0: the ZeroPole columns
# are rk4's step responses at h = 1/64 against lsim's exact ones, which
# differ by rk4's error (measured: 7.5e-9 of zp_bi's scale; the same
# model under --solver cvode --rtol 1e-13 agrees to 3e-12, so the
# difference is rk4's); the Derivative columns are
# exact quotients of exact binary fractions, equal to the bit.
set(_golden ${CMAKE_CURRENT_SOURCE_DIR}/../golden.sh)
blockc_add_model(NAME continuous DIAGRAM continuous.xml)
add_test(NAME blocks_continuous
  COMMAND sh ${_golden} $<TARGET_FILE:continuous> $<TARGET_FILE:tracecmp>
          ${CMAKE_CURRENT_SOURCE_DIR}/continuous.csv 2e-8 0)

# The batch target: a sweep of p (zp_tun's pole and gain), every instance
# equal to the single process with that value (tests/batch).  With nvcc,
# the CUDA program of the same sweep checks itself against the CPU on a
# GPU (skipped without one).
if(TARGET brt_batch)
  set(_sweep "p=0.5:4:5")
  blockc_add_batch_model(NAME continuous DIAGRAM continuous.xml
    EXECUTABLE continuous_batch_t)
  add_test(NAME batch_identical_continuous
    COMMAND sh ${PROJECT_SOURCE_DIR}/tests/batch/identical.sh
            $<TARGET_FILE:continuous> $<TARGET_FILE:continuous_batch_t>
            "${_sweep}" "p=%s")
  if(CMAKE_CUDA_COMPILER)
    blockc_add_cuda_model(NAME continuous DIAGRAM continuous.xml
      EXECUTABLE continuous_cuda_t)
    add_test(NAME cuda_check_continuous
      COMMAND sh ${PROJECT_SOURCE_DIR}/tests/batch/cuda_check.sh
              $<TARGET_FILE:continuous_cuda_t> "${_sweep}")
    set_tests_properties(cuda_check_continuous PROPERTIES SKIP_RETURN_CODE 77)
  endif()
endif()

# The MPI target over 2 ranks that blockc chooses: exact coupling is the
# single process byte for byte (tests/mpi/exact.sh).
if(TARGET brt_mpi)
  blockc_add_mpi_model(NAME continuous DIAGRAM continuous.xml RANKS 2
    EXECUTABLE continuous_auto2)
  add_test(NAME mpi_exact_continuous_auto2
    COMMAND sh ${PROJECT_SOURCE_DIR}/tests/mpi/exact.sh
            $<TARGET_FILE:continuous> $<TARGET_FILE:continuous_auto2> 2)
  set_tests_properties(mpi_exact_continuous_auto2 PROPERTIES RUN_SERIAL TRUE)
endif()
