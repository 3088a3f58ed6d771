# tests/scale: big models.
#
#   split     a function written in parts (blockc --split-blocks) computes
#             what the whole function does, bit for bit, on diagrams of
#             every block family (split.sh)
set(_d ${PROJECT_SOURCE_DIR})
add_test(NAME scale_split
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/split.sh $<TARGET_FILE:blockc>
          ${CMAKE_CURRENT_BINARY_DIR}/split
          ${_d}/diagrams/mass_spring_damper.xml
          ${_d}/diagrams/kvasnica_longitudinal.xml
          ${_d}/diagrams/pid_loop.xml
          ${_d}/diagrams/digital_pid.xml
          ${_d}/diagrams/lift_table.xml
          ${_d}/diagrams/nasa/atmos_06.xml
          ${_d}/tests/traces/block_zoo.xml
          ${_d}/tests/traces/lane_oscillators.xml
          ${_d}/tests/traces/limited_integrators.xml
          ${_d}/tests/blocks/discrete/discrete_zoo.xml
          ${_d}/tests/blocks/discrete/delay_zoo.xml
          ${_d}/tests/blocks/discrete/enabled_zoo.xml
          ${_d}/tests/blocks/discrete/held_cut.xml
          ${_d}/tests/blocks/discrete/reposition.xml
          ${_d}/tests/blocks/env/env_nasa.xml
          ${_d}/tests/blocks/lookup/lut2d.xml
          ${_d}/tests/blocks/lookup/lutnd.xml
          ${_d}/tests/blocks/nonlinear/nl_math.xml
          ${_d}/tests/blocks/nonlinear/nl_switch.xml
          ${_d}/tests/sixdof/rocket.xml)

#   mixed_5000  a generated 5000-block model of every block family
#             (bench/gen_mixed.awk), built the way a user builds it
#             (blockc_add_model: its functions' parts in files of their
#             own), runs with every output finite and equals, bit for bit,
#             the same model written as one file (big.sh)
set(_mixed ${CMAKE_CURRENT_BINARY_DIR}/mixed_5000.xml)
execute_process(COMMAND awk -v n=5000 -f ${PROJECT_SOURCE_DIR}/bench/gen_mixed.awk
                OUTPUT_FILE ${_mixed} RESULT_VARIABLE _rc)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "bench/gen_mixed.awk failed")
endif()
blockc_add_model(NAME mixed_5000 DIAGRAM ${_mixed} SOLVERS rk4)
add_test(NAME scale_mixed_5000
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/big.sh $<TARGET_FILE:blockc>
          $<TARGET_FILE:mixed_5000> ${_mixed}
          ${CMAKE_CURRENT_BINARY_DIR}/mixed_5000_gen
          ${CMAKE_CURRENT_BINARY_DIR}/big)

#   mpi_mixed_5000  the same model over 2 MPI ranks, built the way a
#             user builds it (blockc_add_mpi_model: the single process's
#             parts in files of their own, each rank's functions in parts):
#             its trace is the single process's, bit for bit (exact.sh)
if(TARGET brt_mpi)
  blockc_add_mpi_model(NAME mixed_5000 DIAGRAM ${_mixed} SOLVERS rk4 RANKS 2)
  add_test(NAME mpi_mixed_5000
    COMMAND ${CMAKE_COMMAND} -E env EXACT_METHODS=rk4
            sh ${PROJECT_SOURCE_DIR}/tests/mpi/exact.sh $<TARGET_FILE:mixed_5000>
            $<TARGET_FILE:mixed_5000_mpi> 2)
  set_tests_properties(mpi_mixed_5000 PROPERTIES RUN_SERIAL TRUE)
endif()

#   share     identical derived coefficients are stored once and read by
#             every block that has them, after --param and in batch too
#             (share.sh, share.xml)
add_test(NAME scale_share
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/share.sh $<TARGET_FILE:blockc>
          ${CMAKE_CURRENT_SOURCE_DIR}/share.xml ${CMAKE_CURRENT_BINARY_DIR}/share)
