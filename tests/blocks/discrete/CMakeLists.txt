# Discrete-time blocks and blocks with memory: golden traces from the
# blocks' difference equations in NumPy (discrete_zoo_ref.py) and, for
# the multirate example, from the loop with its plant discretized
# exactly (digital_pid_ref.py).
set(_golden ${CMAKE_CURRENT_SOURCE_DIR}/../golden.sh)

blockc_add_model(NAME discrete_zoo DIAGRAM discrete_zoo.xml)
# rk4 on a held (piecewise-constant) input is exact up to rounding, and
# the difference equations are the same arithmetic: 1e-12.
add_test(NAME golden_discrete_zoo
  COMMAND ${_golden} $<TARGET_FILE:discrete_zoo> $<TARGET_FILE:tracecmp>
          ${CMAKE_CURRENT_SOURCE_DIR}/discrete_zoo_ref.csv 1e-12 0)

# The 50 Hz controller and the 1 kHz plant against the exact
# discretization: the difference is rk4's error on the plant, 1e-13
# measured; 1e-10 allowed.  CVODE (with blockc's own update at every
# major step) must agree too, to its tolerance.
add_test(NAME golden_digital_pid
  COMMAND ${_golden} $<TARGET_FILE:digital_pid> $<TARGET_FILE:tracecmp>
          ${CMAKE_CURRENT_SOURCE_DIR}/digital_pid_ref.csv 1e-10 0)
add_test(NAME golden_digital_pid_cvode
  COMMAND ${_golden} $<TARGET_FILE:digital_pid> $<TARGET_FILE:tracecmp>
          ${CMAKE_CURRENT_SOURCE_DIR}/digital_pid_ref.csv 1e-8 0
          --solver cvode --rtol 1e-12 --atol 1e-14)

# The batch target runs the same update and stages per instance: bit for
# bit the single process's run with that instance's parameters.
if(TARGET brt_batch)
  foreach(case
      "digital_pid;${PROJECT_SOURCE_DIR}/diagrams/digital_pid.xml;kp=0.5:1.2:4;kp=%s"
      "discrete_zoo;${CMAKE_CURRENT_SOURCE_DIR}/discrete_zoo.xml;g=1:3:3;g=%s")
    list(GET case 0 m)
    list(GET case 1 d)
    list(GET case 2 sweep)
    list(GET case 3 template)
    blockc_add_batch_model(NAME ${m} DIAGRAM ${d} EXECUTABLE ${m}_batch_t)
    add_test(NAME batch_identical_${m}
      COMMAND sh ${PROJECT_SOURCE_DIR}/tests/batch/identical.sh
              $<TARGET_FILE:${m}> $<TARGET_FILE:${m}_batch_t> "${sweep}" "${template}")
    if(CMAKE_CUDA_COMPILER)
      blockc_add_cuda_model(NAME ${m} DIAGRAM ${d} EXECUTABLE ${m}_cuda_t)
      add_test(NAME cuda_check_${m}
        COMMAND sh ${PROJECT_SOURCE_DIR}/tests/batch/cuda_check.sh
                $<TARGET_FILE:${m}_cuda_t> "${sweep}")
      set_tests_properties(cuda_check_${m} PROPERTIES SKIP_RETURN_CODE 77)
    endif()
  endforeach()
endif()

# A run may not change the step that the discrete rates are counted in:
# exit status 2 (bad command line) and the reason.
add_test(NAME discrete_step_kept
  COMMAND sh -c "\"$0\" --step 0.002 --out /dev/null 2>&1; test $? -eq 2" $<TARGET_FILE:digital_pid>)
set_tests_properties(discrete_step_kept PROPERTIES
  PASS_REGULAR_EXPRESSION "--step 0.002: the model's discrete rates are counted in its steps of 0.001 s")
