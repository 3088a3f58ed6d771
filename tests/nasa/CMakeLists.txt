# NASA's 6DoF check cases (NASA/TM-2015-218675; the data in data/ and the
# tolerances in *.tol come from make_refs.py, which reads the published
# trajectories): diagrams/nasa/atmos_0N against SIM 05, every column the
# diagram writes, each within twice the difference between SIM 04 and
# SIM 05; the flat-earth SixDofBody on case 2.  docs/nasa-checkcases.md
# has the tables (nasacmp --md).
add_executable(nasacmp nasacmp.c)
target_link_libraries(nasacmp PRIVATE m)
set(_nasa ${CMAKE_CURRENT_SOURCE_DIR})
foreach(c 01 02 03 06)
  add_test(NAME nasa_atmos_${c}
    COMMAND sh ${_nasa}/run.sh $<TARGET_FILE:atmos_${c}> $<TARGET_FILE:nasacmp>
            atmos_${c} ${_nasa})
endforeach()
blockc_add_model(NAME atmos_02_flat DIAGRAM ${_nasa}/atmos_02_flat.xml)
add_test(NAME nasa_atmos_02_flat
  COMMAND sh ${_nasa}/run.sh $<TARGET_FILE:atmos_02_flat>
          $<TARGET_FILE:nasacmp> atmos_02_flat ${_nasa})

# Every backend: a CPU batch over the tunable starting height (case 1),
# drag coefficient (case 6) or the F-16's centre of mass is the single
# process bit for bit; two MPI
# ranks reproduce it byte for byte; nvcc compiles the CUDA target (its
# self-check runs where there is a GPU).
set(_d ${PROJECT_SOURCE_DIR}/diagrams/nasa)
if(TARGET brt_batch)
  foreach(pair "atmos_01;h0=20000:40000:4" "atmos_06;CD=0.05:0.2:4"
               "f16;cg=20:30:4")
    list(GET pair 0 m)
    list(GET pair 1 sweep)
    string(REGEX REPLACE "=.*" "" pname "${sweep}")
    set(_dia ${_d}/${m}.xml)
    if(m STREQUAL "f16")
      set(_dia ${PROJECT_SOURCE_DIR}/diagrams/f16/f16.xml)
    endif()
    blockc_add_batch_model(NAME ${m} DIAGRAM ${_dia}
      EXECUTABLE ${m}_batch_t)
    add_test(NAME batch_identical_${m}
      COMMAND sh ${PROJECT_SOURCE_DIR}/tests/batch/identical.sh
              $<TARGET_FILE:${m}> $<TARGET_FILE:${m}_batch_t> "${sweep}"
              "${pname}=%s")
    if(CMAKE_CUDA_COMPILER)
      blockc_add_cuda_model(NAME ${m} DIAGRAM ${_dia}
        EXECUTABLE ${m}_cuda_t)
      add_test(NAME cuda_check_${m}
        COMMAND sh ${PROJECT_SOURCE_DIR}/tests/batch/cuda_check.sh
                $<TARGET_FILE:${m}_cuda_t> "${sweep}")
      set_tests_properties(cuda_check_${m} PROPERTIES SKIP_RETURN_CODE 77)
    endif()
  endforeach()
endif()
if(TARGET brt_mpi)
  foreach(m atmos_03 atmos_06)
    blockc_add_mpi_model(NAME ${m} DIAGRAM ${_d}/${m}.xml RANKS 2
      EXECUTABLE ${m}_auto2)
    add_test(NAME mpi_exact_${m}
      COMMAND sh ${PROJECT_SOURCE_DIR}/tests/mpi/exact.sh
              $<TARGET_FILE:${m}> $<TARGET_FILE:${m}_auto2> 2)
    set_tests_properties(mpi_exact_${m} PROPERTIES RUN_SERIAL TRUE)
  endforeach()
  # the F-16 over two ranks as its diagram partitions it (aerodynamics
  # and propulsion on rank 1, the equations of motion, the control law
  # and the rest on rank 0; diagrams/CMakeLists.txt builds f16_mpi), from
  # the diagram's start (near the case-11 trim)
  add_test(NAME mpi_exact_f16
    COMMAND sh ${PROJECT_SOURCE_DIR}/tests/mpi/exact.sh
            $<TARGET_FILE:f16> $<TARGET_FILE:f16_mpi> 2)
  set_tests_properties(mpi_exact_f16 PROPERTIES RUN_SERIAL TRUE)
endif()
# blockc --ranks 2 and 3 on every case: no rank over 75 % of the cost
# (a cut through the 6DoF body; the mpi_exact_* above run such a split).
add_test(NAME mpi_balance_nasa
  COMMAND sh ${PROJECT_SOURCE_DIR}/tests/mpi/balance.sh $<TARGET_FILE:blockc> 75
          ${_d}/atmos_01.xml ${_d}/atmos_02.xml ${_d}/atmos_03.xml
          ${_d}/atmos_06.xml)

# NASA's F-16 (diagrams/f16/, its DAVE-ML files) in check cases 11 and
# 13.1-13.3: trimmed by blockc trim with the case's parameter file and
# diagrams/f16/cases/subsonic.trim, flown from the trim's file, every
# column against SIM 05 at whole seconds within twice the SIM 04 - SIM 05
# spread (make_refs.py).
foreach(c 11 13p1 13p2 13p3)
  add_test(NAME nasa_f16_case${c}
    COMMAND sh ${_nasa}/f16.sh $<TARGET_FILE:blockc> $<TARGET_FILE:f16>
            $<TARGET_FILE:nasacmp> ${c} ${_nasa})
endforeach()
# Its modes in the case-11 trim (blockc linearize), each in its band, the
# phugoid and the Dutch roll against the nonlinear model.
add_test(NAME nasa_f16_modes
  COMMAND sh ${_nasa}/f16_modes.sh $<TARGET_FILE:blockc> $<TARGET_FILE:f16>
          ${_nasa})
# A Monte-Carlo of 10 000 dispersed F-16 starts in one CPU batch, 17 of
# them against the single process bit for bit (bench/f16 flies them
# longer).
if(TARGET f16_batch_t)
  add_test(NAME batch_montecarlo_f16
    COMMAND sh ${_nasa}/f16_montecarlo.sh $<TARGET_FILE:blockc>
            $<TARGET_FILE:f16> $<TARGET_FILE:f16_batch_t> ${_nasa} 10000 2)
endif()
# F16_gnc's circling guidance, both of its circles (gnc = 1).
add_test(NAME nasa_f16_gnc
  COMMAND sh ${_nasa}/f16_gnc.sh $<TARGET_FILE:blockc> $<TARGET_FILE:f16>
          ${_nasa})
