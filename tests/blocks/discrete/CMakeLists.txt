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

# Delay, Difference, DiscreteDerivative, TappedDelay, DiscreteFIR,
# DiscreteFilter and DiscreteZeroPole against delay_zoo_ref.py: closed
# forms for the delays, scipy.signal.lfilter for the filters (a direct
# form other than blockc's controllable canonical one, so rounding
# differs): 1e-12.
blockc_add_model(NAME delay_zoo DIAGRAM delay_zoo.xml)
add_test(NAME golden_delay_zoo
  COMMAND ${_golden} $<TARGET_FILE:delay_zoo> $<TARGET_FILE:tracecmp>
          ${CMAKE_CURRENT_SOURCE_DIR}/delay_zoo_ref.csv 1e-12 0)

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

# DiscretePID against dpid_ref.py, its difference equations in NumPy:
# the controllers' arithmetic is the same (measured 5.6e-16 of the
# scale); the loop's plant is rk4's against the exact step of the held
# command (measured 7.2e-11 of the scale): 1e-9.
blockc_add_model(NAME dpid DIAGRAM dpid.xml)
add_test(NAME golden_dpid
  COMMAND ${_golden} $<TARGET_FILE:dpid> $<TARGET_FILE:tracecmp>
          ${CMAKE_CURRENT_SOURCE_DIR}/dpid_ref.csv 1e-9 0)
block_backends(dpid "kp=0:3:4" "kp=%s")

# LeadLag against leadlag_ref.py, scipy.signal.lfilter (a direct form
# other than blockc's transposed one, so rounding differs): 1e-12.
blockc_add_model(NAME leadlag DIAGRAM leadlag.xml)
add_test(NAME golden_leadlag
  COMMAND ${_golden} $<TARGET_FILE:leadlag> $<TARGET_FILE:tracecmp>
          ${CMAKE_CURRENT_SOURCE_DIR}/leadlag_ref.csv 1e-12 0)
block_backends(leadlag "g=0:3:4" "g=%s")

# FirstOrderHold against foh_ref.py, the formula at the samples the
# block takes (every 10th step, and ceil(2.5 n) for a period the grid
# does not divide) and the exact integral of its piecewise-linear
# output: rtol 1e-13 (measured 1.5e-15).
blockc_add_model(NAME foh DIAGRAM foh.xml)
add_test(NAME golden_foh
  COMMAND ${_golden} $<TARGET_FILE:foh> $<TARGET_FILE:tracecmp>
          ${CMAKE_CURRENT_SOURCE_DIR}/foh.csv 1e-13 0)
block_backends(foh "g=0.5:2:4" "g=%s")

# Delay with an external initial condition, against delayic_ref.py (hit
# by hit, the first hit and a reset taking the x0 input): rtol 1e-15
# (measured 1.1e-16).
blockc_add_model(NAME delayic DIAGRAM delayic.xml)
add_test(NAME golden_delayic
  COMMAND ${_golden} $<TARGET_FILE:delayic> $<TARGET_FILE:tracecmp>
          ${CMAKE_CURRENT_SOURCE_DIR}/delayic.csv 1e-15 0)
block_backends(delayic "g=0:2:3" "g=%s")

# Function-call subsystems (TriggerPort edge="function-call") called by
# FunctionCallGenerators, against fcall_ref.py, the calls and samples
# from the call times in whole steps: rtol 1e-14 (measured 3.3e-16, the
# sines' rounding; the call counts exact).
blockc_add_model(NAME fcall DIAGRAM fcall.xml)
add_test(NAME golden_fcall
  COMMAND ${_golden} $<TARGET_FILE:fcall> $<TARGET_FILE:tracecmp>
          ${CMAKE_CURRENT_SOURCE_DIR}/fcall.csv 1e-14 0)
block_backends(fcall "g=0.5:2:4" "g=%s")

# The batch target runs the same update and stages per instance: bit for
# bit the single process's run with that instance's parameters.
if(TARGET brt_batch)
  foreach(case
      "digital_pid;${PROJECT_SOURCE_DIR}/diagrams/digital_pid.xml;kp=0.5:1.2:4;kp=%s"
      "discrete_zoo;${CMAKE_CURRENT_SOURCE_DIR}/discrete_zoo.xml;g=1:3:3;g=%s"
      "delay_zoo;${CMAKE_CURRENT_SOURCE_DIR}/delay_zoo.xml;g=1:3:3;g=%s")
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

# The MPI target: each rank updates the memory of its own blocks at the
# start of every step, and exact coupling is the single process byte for
# byte (tests/mpi/exact.sh): digital_pid over its own partition (the
# controller on rank 1, built in diagrams/) and over 2 ranks that blockc
# chooses, discrete_zoo and delay_zoo over 2 that blockc chooses, and held_cut, whose
# partition puts memory on both sides of the cut (in the derivatives'
# exchange and in the update's).  Decoupled coupling delays only the
# derivatives' signals, the update and the outputs stay exact: with its
# own partition, digital_pid's stages read nothing across the cut, so
# its decoupled trace is the single process's too.
blockc_add_model(NAME held_cut DIAGRAM held_cut.xml)
if(TARGET brt_mpi)
  set(_exact ${PROJECT_SOURCE_DIR}/tests/mpi/exact.sh)
  blockc_add_mpi_model(NAME digital_pid
    DIAGRAM ${PROJECT_SOURCE_DIR}/diagrams/digital_pid.xml RANKS 2
    EXECUTABLE digital_pid_auto2)
  blockc_add_mpi_model(NAME discrete_zoo DIAGRAM discrete_zoo.xml RANKS 2
    EXECUTABLE discrete_zoo_auto2)
  blockc_add_mpi_model(NAME held_cut DIAGRAM held_cut.xml)
  blockc_add_mpi_model(NAME delay_zoo DIAGRAM delay_zoo.xml RANKS 2
    EXECUTABLE delay_zoo_auto2)
  foreach(case "digital_pid;digital_pid_mpi" "digital_pid;digital_pid_auto2"
               "discrete_zoo;discrete_zoo_auto2" "held_cut;held_cut_mpi"
               "delay_zoo;delay_zoo_auto2")
    list(GET case 0 single)
    list(GET case 1 exe)
    add_test(NAME mpi_exact_${exe}
      COMMAND sh ${_exact} $<TARGET_FILE:${single}> $<TARGET_FILE:${exe}> 2)
    set_tests_properties(mpi_exact_${exe} PROPERTIES RUN_SERIAL TRUE)
  endforeach()
  add_test(NAME mpi_decoupled_digital_pid_mpi
    COMMAND sh ${_exact} $<TARGET_FILE:digital_pid>
            $<TARGET_FILE:digital_pid_mpi> 2 --coupling decoupled)
  set_tests_properties(mpi_decoupled_digital_pid_mpi PROPERTIES RUN_SERIAL TRUE)
endif()

# A run may not change the step that the discrete rates are counted in:
# exit status 2 (bad command line) and the reason.
add_test(NAME discrete_step_kept
  COMMAND sh -c "\"$0\" --step 0.002 --out /dev/null 2>&1; test $? -eq 2" $<TARGET_FILE:digital_pid>)
set_tests_properties(discrete_step_kept PROPERTIES
  PASS_REGULAR_EXPRESSION "--step 0.002: the model's discrete rates are counted in its steps of 0.001 s")

# Enabled (held, reset) and triggered subsystems against their semantics
# in NumPy: an Integrator of a constant gains exactly h per enabled step
# up to rounding, so 1e-12.
blockc_add_model(NAME enabled_zoo DIAGRAM enabled_zoo.xml)
add_test(NAME golden_enabled_zoo
  COMMAND ${_golden} $<TARGET_FILE:enabled_zoo> $<TARGET_FILE:tracecmp>
          ${CMAKE_CURRENT_SOURCE_DIR}/enabled_zoo_ref.csv 1e-12 0)

# Integrators reset through their ports against the exact solution: the
# reset instants lie on the grid, so what is left is rk4's error on
# cos t (h = 0.01): 1e-10 allowed.
blockc_add_model(NAME reposition DIAGRAM reposition.xml)
add_test(NAME golden_reposition
  COMMAND ${_golden} $<TARGET_FILE:reposition> $<TARGET_FILE:tracecmp>
          ${CMAKE_CURRENT_SOURCE_DIR}/reposition_ref.csv 1e-10 0)

# The subsystems and resets batched: bit for bit the single process.
if(TARGET brt_batch)
  foreach(case
      "enabled_zoo;${CMAKE_CURRENT_SOURCE_DIR}/enabled_zoo.xml;rate=0.5:1.5:3;rate=%s"
      "reposition;${CMAKE_CURRENT_SOURCE_DIR}/reposition.xml;where=-1:5:4;where=%s")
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

# ... and on MPI ranks: each enabled or triggered subsystem stays on the
# rank of its port block; byte-identical traces.
if(TARGET brt_mpi)
  blockc_add_mpi_model(NAME enabled_zoo DIAGRAM enabled_zoo.xml RANKS 3
    EXECUTABLE enabled_zoo_auto3)
  blockc_add_mpi_model(NAME reposition DIAGRAM reposition.xml RANKS 2
    EXECUTABLE reposition_auto2)
  foreach(case "enabled_zoo;enabled_zoo_auto3;3" "reposition;reposition_auto2;2")
    list(GET case 0 single)
    list(GET case 1 exe)
    list(GET case 2 n)
    add_test(NAME mpi_exact_${exe}
      COMMAND sh ${PROJECT_SOURCE_DIR}/tests/mpi/exact.sh
              $<TARGET_FILE:${single}> $<TARGET_FILE:${exe}> ${n})
    set_tests_properties(mpi_exact_${exe} PROPERTIES RUN_SERIAL TRUE)
  endforeach()
endif()
