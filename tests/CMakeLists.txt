# The test suite, run by ctest.  Each test names its independent
# reference: exact solutions, CVODE at tight tolerance, checked-in golden
# files, expected diagnostics.
find_package(PkgConfig REQUIRED)
# every fixed-step method in the test models: the tests run each one
# (tests/runtime/solvers.sh checks a model that carries one alone)
set(BLOCKC_SOLVERS all)
pkg_check_modules(CHECK REQUIRED IMPORTED_TARGET check)

add_subdirectory(expr)
add_subdirectory(runtime)
add_subdirectory(diagnostics)
add_subdirectory(names)
add_subdirectory(unit)
add_subdirectory(blocks)
add_subdirectory(sixdof)
add_subdirectory(nasa)
add_subdirectory(daveml)
add_subdirectory(difftrace)
add_subdirectory(fmt)
add_subdirectory(graph)
add_subdirectory(goldentest)
add_subdirectory(scale)
add_subdirectory(misuse)
add_subdirectory(trim)
add_subdirectory(zerocross)
add_subdirectory(dcmotor)

add_executable(tracecmp tools/tracecmp.c)
target_link_libraries(tracecmp PRIVATE m)

# generated/ is a golden set: regenerated and compared byte for byte.
add_test(NAME generated
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden/check_generated.sh
          $<TARGET_FILE:blockc> ${PROJECT_SOURCE_DIR})

# Models used only by tests.
blockc_add_model(NAME logistic DIAGRAM traces/logistic.xml)
blockc_add_model(NAME forced_oscillator DIAGRAM traces/forced_oscillator.xml)
blockc_add_model(NAME lane_oscillators DIAGRAM traces/lane_oscillators.xml)

add_executable(test_convergence unit/test_convergence.c)
target_link_libraries(test_convergence PRIVATE logistic_model
  forced_oscillator_model lane_oscillators_model PkgConfig::CHECK m)
add_test(NAME convergence COMMAND test_convergence)

# Golden traces: every example's fixed-step trace against CVODE at
# rtol 1e-12 (the tolerance per example is in traces/rk4_vs_cvode.sh).
blockc_add_model(NAME block_zoo DIAGRAM traces/block_zoo.xml)
blockc_add_model(NAME limited_integrators DIAGRAM traces/limited_integrators.xml)
foreach(model kvasnica_longitudinal mass_spring_damper pid_loop block_zoo
        lane_oscillators limited_integrators)
  add_test(NAME trace_${model}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/traces/rk4_vs_cvode.sh
            $<TARGET_FILE:${model}> $<TARGET_FILE:tracecmp> ${model})
endforeach()

# Root Inports fed from a CSV file at run time.
blockc_add_model(NAME inport_integral DIAGRAM traces/inport_integral.xml)
add_test(NAME inport COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/traces/inport.sh
         $<TARGET_FILE:inport_integral>)

# The MPI backend (tests/mpi): exact coupling reproduces the single
# process bit for bit, for every method; decoupled coupling's error is
# reported and must be what a one-step delay gives.  The partitions are
# the diagrams' own (kvasnica_longitudinal as in the seed, 5 ranks on 2
# cores: oversubscribed) and ones blockc chose with --ranks 2.
if(TARGET brt_mpi)
  set(_mpi ${CMAKE_CURRENT_SOURCE_DIR}/mpi)
  blockc_add_mpi_model(NAME kvasnica_longitudinal RANKS 2
    DIAGRAM ${PROJECT_SOURCE_DIR}/diagrams/kvasnica_longitudinal.xml
    EXECUTABLE kvasnica_auto2)
  blockc_add_mpi_model(NAME mass_spring_damper RANKS 2
    DIAGRAM ${PROJECT_SOURCE_DIR}/diagrams/mass_spring_damper.xml
    EXECUTABLE mass_spring_damper_auto2)
  blockc_add_mpi_model(NAME block_zoo DIAGRAM traces/block_zoo.xml RANKS 2
    EXECUTABLE block_zoo_auto2)
  blockc_add_mpi_model(NAME lane_oscillators DIAGRAM traces/lane_oscillators.xml
    RANKS 2 EXECUTABLE lane_oscillators_auto2)
  # 3 ranks of pid_loop: more than its groups joined by feedthrough, so
  # blockc cuts inputs of derivatives too (a second exchange per stage)
  blockc_add_mpi_model(NAME pid_loop RANKS 3
    DIAGRAM ${PROJECT_SOURCE_DIR}/diagrams/pid_loop.xml EXECUTABLE pid_loop_auto3)
  blockc_add_mpi_model(NAME limited_integrators RANKS 2
    DIAGRAM traces/limited_integrators.xml EXECUTABLE limited_integrators_auto2)
  # name single-process mpi-executable ranks decoupled-expectation step
  foreach(case
      "kvasnica5;kvasnica_longitudinal;kvasnica_longitudinal_mpi;5;zero;0.01"
      "kvasnica_auto2;kvasnica_longitudinal;kvasnica_auto2;2;zero;0.01"
      "pid_loop2;pid_loop;pid_loop_mpi;2;first-order;0.001"
      "pid_loop_auto3;pid_loop;pid_loop_auto3;3;first-order;0.001"
      "mass_spring_damper_auto2;mass_spring_damper;mass_spring_damper_auto2;2;first-order;0.01"
      "block_zoo_auto2;block_zoo;block_zoo_auto2;2;first-order;0.005"
      "lane_oscillators_auto2;lane_oscillators;lane_oscillators_auto2;2;first-order;0.01"
      "limited_integrators_auto2;limited_integrators;limited_integrators_auto2;2;first-order;0.01")
    list(GET case 0 name)
    list(GET case 1 single)
    list(GET case 2 exe)
    list(GET case 3 n)
    list(GET case 4 expect)
    list(GET case 5 h)
    add_test(NAME mpi_exact_${name}
      COMMAND sh ${_mpi}/exact.sh $<TARGET_FILE:${single}> $<TARGET_FILE:${exe}> ${n})
    add_test(NAME mpi_decoupled_${name}
      COMMAND sh ${_mpi}/decoupled.sh $<TARGET_FILE:${single}> $<TARGET_FILE:${exe}>
              ${n} $<TARGET_FILE:tracecmp> ${expect} ${h})
    set_tests_properties(mpi_exact_${name} mpi_decoupled_${name}
      PROPERTIES RUN_SERIAL TRUE)
  endforeach()
  # A rank killed, exiting or hanging, the wrong rank count, two diagrams.
  add_test(NAME mpi_faults
    COMMAND sh ${_mpi}/faults.sh $<TARGET_FILE:kvasnica_longitudinal_mpi>
            $<TARGET_FILE:pid_loop_mpi> $<TARGET_FILE:kvasnica_auto2>)
  set_tests_properties(mpi_faults PROPERTIES RUN_SERIAL TRUE)
  # Two builds of kvasnica_longitudinal that differ in one fixed
  # coefficient (den tunable="false", den[2] 1.1338 and 2.1338), made
  # from the diagram when CMake configures: a job mixing them is refused.
  file(READ ${PROJECT_SOURCE_DIR}/diagrams/kvasnica_longitudinal.xml _kv)
  string(REPLACE "<param name=\"den\" value="
                 "<param name=\"den\" tunable=\"false\" value=" _kv "${_kv}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/fixed_a/kvasnica_longitudinal.xml "${_kv}")
  string(REPLACE "1.1338" "2.1338" _kv "${_kv}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/fixed_b/kvasnica_longitudinal.xml "${_kv}")
  foreach(v a b)
    blockc_add_mpi_model(NAME kvasnica_longitudinal
      DIAGRAM ${CMAKE_CURRENT_BINARY_DIR}/fixed_${v}/kvasnica_longitudinal.xml
      EXECUTABLE kvasnica_fixed_${v}_mpi)
  endforeach()
  add_test(NAME mpi_hash_mixed
    COMMAND sh ${_mpi}/mixed.sh $<TARGET_FILE:kvasnica_fixed_a_mpi>
            $<TARGET_FILE:kvasnica_fixed_b_mpi>)
  set_tests_properties(mpi_hash_mixed PROPERTIES RUN_SERIAL TRUE)
  # find_package(Blockc) after cmake --install: blockc_add_mpi_model
  # (and, with nvcc, blockc_add_cuda_model) work in a user's project
  add_test(NAME mpi_installed
    COMMAND sh ${_mpi}/installed.sh ${PROJECT_BINARY_DIR}
            ${PROJECT_SOURCE_DIR}/diagrams/pid_loop.xml "${CMAKE_CUDA_COMPILER}")
  set_tests_properties(mpi_installed PROPERTIES RUN_SERIAL TRUE)
  # Rank functions in parts (a big model's, here forced with
  # --split-blocks, so that nearly every signal crosses a part, and the
  # signals that cross ranks live in the rank's Signals struct): still the
  # single process bit for bit, for every method.
  foreach(case
      "pid_loop;${PROJECT_SOURCE_DIR}/diagrams/pid_loop.xml;3;1"
      "block_zoo;${CMAKE_CURRENT_SOURCE_DIR}/traces/block_zoo.xml;2;2"
      "limited_integrators;${CMAKE_CURRENT_SOURCE_DIR}/traces/limited_integrators.xml;2;1"
      "enabled_zoo;${CMAKE_CURRENT_SOURCE_DIR}/blocks/discrete/enabled_zoo.xml;2;1"
      "rocket;${CMAKE_CURRENT_SOURCE_DIR}/sixdof/rocket.xml;3;1")
    list(GET case 0 m)
    list(GET case 1 d)
    list(GET case 2 n)
    list(GET case 3 k)
    blockc_add_mpi_model(NAME ${m} DIAGRAM ${d} RANKS ${n}
      EXECUTABLE ${m}_split${k}_mpi OPTIONS --split-blocks ${k})
    add_test(NAME mpi_split_${m}
      COMMAND sh ${_mpi}/exact.sh $<TARGET_FILE:${m}> $<TARGET_FILE:${m}_split${k}_mpi> ${n})
    set_tests_properties(mpi_split_${m} PROPERTIES RUN_SERIAL TRUE)
  endforeach()
endif()
# The partition hash that the ranks compare covers every value.
add_test(NAME mpi_hash_values
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/mpi/hash.sh $<TARGET_FILE:blockc>
          ${PROJECT_SOURCE_DIR}/diagrams/kvasnica_longitudinal.xml)

# The batch target (tests/batch): every instance of a sweep is the single
# process bit for bit, final outputs and a traced instance's rows; and
# the CUDA target, whose programs self-check against a CPU run on a GPU
# and report "skipped: no GPU" without one.
if(TARGET brt_batch)
  set(_bt ${CMAKE_CURRENT_SOURCE_DIR}/batch)
  foreach(case
      "kvasnica_longitudinal;${PROJECT_SOURCE_DIR}/diagrams/kvasnica_longitudinal.xml;den[2]=1.0:1.3:4;den=[1 %s 62.7975 28.6585 4.09291]"
      "pid_loop;${PROJECT_SOURCE_DIR}/diagrams/pid_loop.xml;kp=1:3:5;kp=%s"
      "mass_spring_damper;${PROJECT_SOURCE_DIR}/diagrams/mass_spring_damper.xml;k=2:6:9;k=%s"
      "block_zoo;${CMAKE_CURRENT_SOURCE_DIR}/traces/block_zoo.xml;K[4]=1.5:2.5:3;K=[1 0.5 -0.25 %s]"
      "limited_integrators;${CMAKE_CURRENT_SOURCE_DIR}/traces/limited_integrators.xml;g=1:3:3;g=%s")
    list(GET case 0 m)
    list(GET case 1 d)
    list(GET case 2 sweep)
    list(GET case 3 template)
    blockc_add_batch_model(NAME ${m} DIAGRAM ${d} EXECUTABLE ${m}_batch_t)
    if(sweep)
      add_test(NAME batch_identical_${m}
        COMMAND sh ${_bt}/identical.sh $<TARGET_FILE:${m}> $<TARGET_FILE:${m}_batch_t>
                "${sweep}" "${template}")
    endif()
    if(CMAKE_CUDA_COMPILER AND sweep)
      blockc_add_cuda_model(NAME ${m} DIAGRAM ${d} EXECUTABLE ${m}_cuda_t)
      add_test(NAME cuda_check_${m}
        COMMAND sh ${_bt}/cuda_check.sh $<TARGET_FILE:${m}_cuda_t> "${sweep}")
      set_tests_properties(cuda_check_${m} PROPERTIES SKIP_RETURN_CODE 77)
    endif()
  endforeach()
  # A big model's CUDA kernel (forced here with --split-blocks) steps an
  # instance with the single process's own step, in parts: it compiles
  # with nvcc, and on a GPU checks itself against the CPU.
  if(CMAKE_CUDA_COMPILER)
    blockc_add_cuda_model(NAME block_zoo DIAGRAM traces/block_zoo.xml
      EXECUTABLE block_zoo_split_cuda OPTIONS --split-blocks 2)
    add_test(NAME cuda_check_block_zoo_split
      COMMAND sh ${_bt}/cuda_check.sh $<TARGET_FILE:block_zoo_split_cuda>
              "K[4]=1.5:2.5:3")
    set_tests_properties(cuda_check_block_zoo_split PROPERTIES SKIP_RETURN_CODE 77)
    # its host path (--cpu), which needs no GPU: the single process bit
    # for bit
    add_test(NAME cuda_cpu_block_zoo_split
      COMMAND ${CMAKE_COMMAND} -E env BATCH_OPTS=--cpu
              sh ${_bt}/identical.sh $<TARGET_FILE:block_zoo>
              $<TARGET_FILE:block_zoo_split_cuda> "K[4]=1.5:2.5:3"
              "K=[1 0.5 -0.25 %s]")
  endif()
  # blockc_add_batch_model(... NATIVE) and BLOCKC_BATCH_NATIVE reach the
  # compile line, in a user's project against the installed blockc.
  add_test(NAME batch_native
    COMMAND sh ${_bt}/native.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
endif()

# A run's parameter values get the checks blockc gives the diagram's
# (runtime/params.sh: single process through blockc test, and the batch).
if(TARGET brt_batch)
  add_test(NAME runtime_params
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/runtime/params.sh
            $<TARGET_FILE:blockc>
            ${PROJECT_SOURCE_DIR}/diagrams/kvasnica_longitudinal.xml
            ${CMAKE_CURRENT_SOURCE_DIR}/runtime/limits.xml
            $<TARGET_FILE:kvasnica_longitudinal_batch_t>
            ${CMAKE_CURRENT_BINARY_DIR}/runtime/params)
endif()
