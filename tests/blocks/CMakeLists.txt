# Golden-trace and cross-backend tests of the block library, one folder
# per family.  Each model's reference trace is data made by an
# independent implementation (NumPy/SciPy scripts beside the data, or an
# exact solution), never by blockc.
# block_backends(MODEL SWEEP TEMPLATE): the cross-backend tests of the
# block-library diagram MODEL.xml (its single-process target MODEL must
# exist): the CPU batch of the sweep SWEEP (NAME=LO:HI:N), every instance
# equal to the single process run with --param TEMPLATE of its value
# (tests/batch/identical.sh); with nvcc, the CUDA program of the same
# sweep, which checks itself against the CPU on a GPU (skipped without
# one); and the MPI target over the 2 ranks blockc chooses, exact
# coupling byte for byte (tests/mpi/exact.sh).
function(block_backends m sweep template)
  if(TARGET brt_batch)
    blockc_add_batch_model(NAME ${m} DIAGRAM ${m}.xml EXECUTABLE ${m}_batch_t)
    add_test(NAME batch_identical_${m}
      COMMAND sh ${PROJECT_SOURCE_DIR}/tests/batch/identical.sh
              $<TARGET_FILE:${m}> $<TARGET_FILE:${m}_batch_t>
              "${sweep}" "${template}")
    if(CMAKE_CUDA_COMPILER)
      blockc_add_cuda_model(NAME ${m} DIAGRAM ${m}.xml EXECUTABLE ${m}_cuda_t)
      add_test(NAME cuda_check_${m}
        COMMAND sh ${PROJECT_SOURCE_DIR}/tests/batch/cuda_check.sh
                $<TARGET_FILE:${m}_cuda_t> "${sweep}")
      set_tests_properties(cuda_check_${m} PROPERTIES SKIP_RETURN_CODE 77)
    endif()
  endif()
  if(TARGET brt_mpi)
    blockc_add_mpi_model(NAME ${m} DIAGRAM ${m}.xml RANKS 2
      EXECUTABLE ${m}_auto2)
    add_test(NAME mpi_exact_${m}_auto2
      COMMAND sh ${PROJECT_SOURCE_DIR}/tests/mpi/exact.sh
              $<TARGET_FILE:${m}> $<TARGET_FILE:${m}_auto2> 2)
    set_tests_properties(mpi_exact_${m}_auto2 PROPERTIES RUN_SERIAL TRUE)
  endif()
endfunction()

foreach(family discrete nonlinear lookup math sources logic continuous vector action sinks routing)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${family}/CMakeLists.txt)
    add_subdirectory(${family})
  endif()
endforeach()
add_subdirectory(env)
# docs/blocks.md has a row and a section for every block type, and says
# how many there are.
add_test(NAME blocks_docs
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/docs.sh ${PROJECT_SOURCE_DIR})
