# diagrams/dc_motor.xml, a DC motor's speed loop (a DiscretePID at 1 kHz,
# an encoder behind a TransportDelay and a Quantizer, a Difference speed
# estimate, a PulseGenerator load, StopSimulation on overspeed), against
# dc_motor_ref.py: the same loop in NumPy with the motor stepped exactly.
# Each trace must also end on the same row, the step where the motor
# passes 150 rad/s (t = 0.5516).
set(_golden ${PROJECT_SOURCE_DIR}/tests/blocks/golden.sh)
# The reference mode: CVODE at rtol 1e-12, rtol 1e-8 of each column's
# scale (measured: w 1.4e-10, i 1.6e-10; w_est and V, which the
# quantized encoder decides, 1e-16).
add_test(NAME golden_dc_motor_cvode
  COMMAND sh ${_golden} $<TARGET_FILE:dc_motor> $<TARGET_FILE:tracecmp>
          ${CMAKE_CURRENT_SOURCE_DIR}/dc_motor_ref.csv 1e-8 0
          --solver cvode --rtol 1e-12 --atol 1e-14)
# The diagram's rk4 at 0.1 ms: rtol 2e-5, rk4's own error on the
# armature's fast pole (R/L = 2000/s, h R/L = 0.2; measured i 6.1e-6,
# w 6.7e-8 of the scale); the encoder counts and the voltage are the
# reference's to 1e-16 all the same, so the run stops on the same row.
add_test(NAME golden_dc_motor
  COMMAND sh ${_golden} $<TARGET_FILE:dc_motor> $<TARGET_FILE:tracecmp>
          ${CMAKE_CURRENT_SOURCE_DIR}/dc_motor_ref.csv 2e-5 0)
# The batch (instances with overspeed limits from 140 to 170 rad/s stop
# on different rows, or not at all) and 2 MPI ranks: bit for bit the
# single process.
if(TARGET brt_batch)
  blockc_add_batch_model(NAME dc_motor
    DIAGRAM ${PROJECT_SOURCE_DIR}/diagrams/dc_motor.xml
    EXECUTABLE dc_motor_batch_t)
  add_test(NAME batch_identical_dc_motor
    COMMAND sh ${PROJECT_SOURCE_DIR}/tests/batch/identical.sh
            $<TARGET_FILE:dc_motor> $<TARGET_FILE:dc_motor_batch_t>
            "wmax=140:170:4" "wmax=%s")
endif()
if(TARGET brt_mpi)
  blockc_add_mpi_model(NAME dc_motor
    DIAGRAM ${PROJECT_SOURCE_DIR}/diagrams/dc_motor.xml RANKS 2
    EXECUTABLE dc_motor_auto2)
  add_test(NAME mpi_exact_dc_motor_auto2
    COMMAND sh ${PROJECT_SOURCE_DIR}/tests/mpi/exact.sh
            $<TARGET_FILE:dc_motor> $<TARGET_FILE:dc_motor_auto2> 2)
  set_tests_properties(mpi_exact_dc_motor_auto2 PROPERTIES RUN_SERIAL TRUE)
endif()
