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
# checks itself against the CPU on a GPU (skipped without one).
if(TARGET brt_batch)
  foreach(case "math_ops;k=0.5:1:3;k=%s" "math_compare;thr=0.25:0.5:5;thr=%s"
               "math_route;k=0.5:1:3;k=%s" "math_pulse;amp=0.5:1:3;amp=%s")
    list(GET case 0 m)
    list(GET case 1 sweep)
    list(GET case 2 template)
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
  endforeach()
endif()

# The MPI target over 2 ranks that blockc chooses: exact coupling is the
# single process byte for byte (tests/mpi/exact.sh).
if(TARGET brt_mpi)
  foreach(m math_ops math_compare math_route math_pulse)
    blockc_add_mpi_model(NAME ${m} DIAGRAM ${m}.xml RANKS 2
      EXECUTABLE ${m}_auto2)
    add_test(NAME mpi_exact_${m}_auto2
      COMMAND sh ${PROJECT_SOURCE_DIR}/tests/mpi/exact.sh
              $<TARGET_FILE:${m}> $<TARGET_FILE:${m}_auto2> 2)
    set_tests_properties(mpi_exact_${m}_auto2 PROPERTIES RUN_SERIAL TRUE)
  endforeach()
endif()
