# Benchmarks, built only on request (the top level adds this directory
# with EXCLUDE_FROM_ALL):
#
#   cmake --build build --target rk4_kvasnica && build/bench/rk4_kvasnica
#   cmake --build build --target bench        # both benchmarks
#
# rk4_kvasnica links the generated model of diagrams/kvasnica_longitudinal
# (the object library kvasnica_longitudinal_model, built with the
# project's flags: -O2 -g in the default RelWithDebInfo build).  Its own
# files get -O2 too, so that every variant is compiled alike; for other
# flags, or for the -O3 -march=native comparison, use bench/run.sh.

add_executable(rk4_kvasnica rk4_kvasnica.c hand_fused.c simulink_style.c)
target_include_directories(rk4_kvasnica PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(rk4_kvasnica PRIVATE -O2)
target_link_libraries(rk4_kvasnica PRIVATE kvasnica_longitudinal_model brt m)
if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  message(STATUS "bench: Debug build; the generated model is not optimised, "
                 "so rk4_kvasnica's ratios mean little")
endif()

add_custom_target(bench
  COMMAND rk4_kvasnica
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/compile_scaling.sh $<TARGET_FILE:blockc>
  DEPENDS rk4_kvasnica blockc
  USES_TERMINAL
  COMMENT "blockc benchmarks")

# The MPI backend's benchmarks (bench/mpi/run.sh runs them):
#   mpi_chains, mpi_chains_mpi  two coupled halves (360 sines, 100 transfer
#                               functions each), on one rank and on two
#   pid_loop_mpi_replay         the message pattern of pid_loop_mpi, in
#                               plain MPI calls and nothing else
if(TARGET brt_mpi)
  find_package(MPI COMPONENTS C REQUIRED)
  set(_chains ${CMAKE_CURRENT_BINARY_DIR}/mpi_chains.xml)
  add_custom_command(OUTPUT ${_chains}
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/mpi/gen_chains.sh 100 360 > ${_chains}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mpi/gen_chains.sh
    VERBATIM)
  add_custom_target(mpi_chains_xml DEPENDS ${_chains})
  blockc_add_model(NAME mpi_chains DIAGRAM ${_chains})
  blockc_add_mpi_model(NAME mpi_chains DIAGRAM ${_chains})
  blockc_add_mpi_model(NAME pid_loop DIAGRAM ${PROJECT_SOURCE_DIR}/diagrams/pid_loop.xml
    EXECUTABLE pid_loop_bench_mpi)
  add_executable(pid_loop_mpi_replay mpi/replay.c
    ${CMAKE_CURRENT_BINARY_DIR}/pid_loop_bench_mpi_gen/pid_loop.c
    ${CMAKE_CURRENT_BINARY_DIR}/pid_loop_bench_mpi_gen/pid_loop_mpi.c)
  target_include_directories(pid_loop_mpi_replay PRIVATE
    ${CMAKE_CURRENT_BINARY_DIR}/pid_loop_bench_mpi_gen)
  target_compile_definitions(pid_loop_mpi_replay PRIVATE
    REPLAY_PARTITION=pid_loop_partition)
  target_link_libraries(pid_loop_mpi_replay PRIVATE MPI::MPI_C brt)
  add_custom_target(bench_mpi
    DEPENDS mpi_chains mpi_chains_mpi pid_loop_bench_mpi pid_loop_mpi_replay
    COMMENT "MPI benchmarks built; run bench/mpi/run.sh")
endif()
