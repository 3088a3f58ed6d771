# The blocks of blockc/blocks/blocks_vector.c: a golden trace against
# NumPy (reference.py, which made vector.csv), and the other backends
# against the single process, bit for bit.
#
# rtol 1e-10 of each column's largest value, atol 0: the products and
# moduli agree to a few ulps (the reference rounds the Hamilton product
# in another order; measured: exact, and 2.4e-16 for QuatInverse, whose
# |q|^2 the reference squares from the rounded norm), the integral of
# |q| to rk4's error (measured: 5.4e-12).
set(_golden ${CMAKE_CURRENT_SOURCE_DIR}/../golden.sh)
blockc_add_model(NAME vector DIAGRAM vector.xml)
add_test(NAME blocks_vector
  COMMAND sh ${_golden} $<TARGET_FILE:vector> $<TARGET_FILE:tracecmp>
          ${CMAKE_CURRENT_SOURCE_DIR}/vector.csv 1e-10 0)

# The batch target: a sweep of k (an element of b, q and r), every
# instance equal to the single process with that value (tests/batch);
# int_mod gives the model the state the batch target needs.  With nvcc, the CUDA program of the same sweep checks itself
# against the CPU on a GPU (skipped without one).
if(TARGET brt_batch)
  set(_sweep "k=-1:1:5")
  blockc_add_batch_model(NAME vector DIAGRAM vector.xml EXECUTABLE vector_batch_t)
  add_test(NAME batch_identical_vector
    COMMAND sh ${PROJECT_SOURCE_DIR}/tests/batch/identical.sh
            $<TARGET_FILE:vector> $<TARGET_FILE:vector_batch_t>
            "${_sweep}" "k=%s")
  if(CMAKE_CUDA_COMPILER)
    blockc_add_cuda_model(NAME vector DIAGRAM vector.xml EXECUTABLE vector_cuda_t)
    add_test(NAME cuda_check_vector
      COMMAND sh ${PROJECT_SOURCE_DIR}/tests/batch/cuda_check.sh
              $<TARGET_FILE:vector_cuda_t> "${_sweep}")
    set_tests_properties(cuda_check_vector PROPERTIES SKIP_RETURN_CODE 77)
  endif()
endif()

# The MPI target over 2 ranks that blockc chooses: exact coupling is the
# single process byte for byte (tests/mpi/exact.sh).
if(TARGET brt_mpi)
  blockc_add_mpi_model(NAME vector DIAGRAM vector.xml RANKS 2
    EXECUTABLE vector_auto2)
  add_test(NAME mpi_exact_vector_auto2
    COMMAND sh ${PROJECT_SOURCE_DIR}/tests/mpi/exact.sh
            $<TARGET_FILE:vector> $<TARGET_FILE:vector_auto2> 2)
  set_tests_properties(mpi_exact_vector_auto2 PROPERTIES RUN_SERIAL TRUE)
endif()
