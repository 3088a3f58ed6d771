# The blocks of blockc/blocks/blocks_sinks.c.
#
# StopSimulation and Display (stop.xml): stop.sh checks the single process against
# reference.py's trace exactly (every value a binary fraction) with every
# fixed-step method, decimated and as a MAT-file, CVODE to 1e-9, and the
# batch's instances (a threshold sweep: they stop at different steps, one
# never) against the single process with their thresholds, bit for bit,
# and the Displays' lines on stderr (single process, CVODE, 2 MPI ranks);
# exact.sh the trace of 2 MPI ranks against the single process's, byte
# for byte; with nvcc, the CUDA program is built (and checks itself
# against the CPU on a GPU).
blockc_add_model(NAME stop DIAGRAM stop.xml)
set(_stop_batch "")
if(TARGET brt_batch)
  blockc_add_batch_model(NAME stop DIAGRAM stop.xml EXECUTABLE stop_batch_t)
  set(_stop_batch $<TARGET_FILE:stop_batch_t>)
  if(CMAKE_CUDA_COMPILER)
    blockc_add_cuda_model(NAME stop DIAGRAM stop.xml EXECUTABLE stop_cuda_t)
    add_test(NAME cuda_check_stop
      COMMAND sh ${PROJECT_SOURCE_DIR}/tests/batch/cuda_check.sh
              $<TARGET_FILE:stop_cuda_t> "threshold=0.3:2.3:3")
    set_tests_properties(cuda_check_stop PROPERTIES SKIP_RETURN_CODE 77)
  endif()
endif()
set(_stop_mpi "")
if(TARGET brt_mpi)
  blockc_add_mpi_model(NAME stop DIAGRAM stop.xml RANKS 2 EXECUTABLE stop_auto2)
  set(_stop_mpi $<TARGET_FILE:stop_auto2>)
  add_test(NAME mpi_exact_stop_auto2
    COMMAND sh ${PROJECT_SOURCE_DIR}/tests/mpi/exact.sh
            $<TARGET_FILE:stop> $<TARGET_FILE:stop_auto2> 2)
  set_tests_properties(mpi_exact_stop_auto2 PROPERTIES RUN_SERIAL TRUE)
endif()
add_test(NAME blocks_sinks_stop
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/stop.sh $<TARGET_FILE:stop>
          "${_stop_batch}" $<TARGET_FILE:tracecmp> ${CMAKE_CURRENT_SOURCE_DIR}
          "${_stop_mpi}")
set_tests_properties(blocks_sinks_stop PROPERTIES RUN_SERIAL TRUE)

# ToFile (tofile.xml): tofile.sh checks the files of the single process
# against reference.py's exactly, the main trace's spelling of numbers,
# decimation with a shorter --stop, CVODE to 1e-9, an unwritable file
# (refused before the run), 2 MPI ranks (rank 0 writes the same files)
# and the batch's refusal.
blockc_add_model(NAME tofile DIAGRAM tofile.xml)
set(_tofile_batch "")
set(_tofile_mpi "")
if(TARGET brt_batch)
  blockc_add_batch_model(NAME tofile DIAGRAM tofile.xml EXECUTABLE tofile_batch_t)
  set(_tofile_batch $<TARGET_FILE:tofile_batch_t>)
endif()
if(TARGET brt_mpi)
  blockc_add_mpi_model(NAME tofile DIAGRAM tofile.xml RANKS 2 EXECUTABLE tofile_auto2)
  set(_tofile_mpi $<TARGET_FILE:tofile_auto2>)
endif()
add_test(NAME blocks_sinks_tofile
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tofile.sh $<TARGET_FILE:tofile>
          "${_tofile_batch}" "${_tofile_mpi}" $<TARGET_FILE:tracecmp>
          ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(blocks_sinks_tofile PROPERTIES RUN_SERIAL TRUE)

# FromWorkspace and FromFile (fromws.xml, with the tables fromws_vec.csv
# and fromws_jump.csv): the golden trace of fromws_reference.py
# (NumPy interp), rtol 1e-14 of each column's largest value (the pieces
# round in another order than interp's slope form; the integral is exact
# in rk4 but summed in another order); the batch (a sweep of the tunable
# value g) and 2 MPI ranks against the single process, bit for bit.
blockc_add_model(NAME fromws DIAGRAM fromws.xml DEPENDS fromws_vec.csv fromws_jump.csv)
add_test(NAME blocks_sinks_fromws
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/../golden.sh $<TARGET_FILE:fromws>
          $<TARGET_FILE:tracecmp> ${CMAKE_CURRENT_SOURCE_DIR}/fromws.csv 1e-14 0)
block_backends(fromws "g=1:3:5" "g=%s")
# FromFile: the same tables from CSV files give FromWorkspace's values
# bit for bit (fromfile.sh; the golden trace above covers them too).
add_test(NAME blocks_sinks_fromfile
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/fromfile.sh $<TARGET_FILE:fromws>)
