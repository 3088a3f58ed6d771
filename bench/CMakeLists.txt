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

# The batch backends' benchmarks:
#   batch_kvasnica   the generated CPU batch kernel of kvasnica against a
#                    hand-written SoA one (bench/batch), one thread
#   <model>_batch, <model>_cuda  for kvasnica_longitudinal and tf4, the
#                    programs bench/gpu/run.sh runs
if(TARGET brt_batch)
  set(_bgen ${CMAKE_CURRENT_BINARY_DIR}/batch_kvasnica_gen)
  file(MAKE_DIRECTORY ${_bgen})
  add_custom_command(
    OUTPUT ${_bgen}/kvasnica_longitudinal.c ${_bgen}/kvasnica_longitudinal.h
           ${_bgen}/kvasnica_longitudinal_batch.c
    COMMAND ${BLOCKC_EXECUTABLE} --target batch
            ${PROJECT_SOURCE_DIR}/diagrams/kvasnica_longitudinal.xml -o ${_bgen}
    DEPENDS blockc ${PROJECT_SOURCE_DIR}/diagrams/kvasnica_longitudinal.xml
    VERBATIM)
  add_executable(batch_kvasnica batch/batch_kvasnica.c batch/hand_soa.c
    ${_bgen}/kvasnica_longitudinal_batch.c)
  set_source_files_properties(${_bgen}/kvasnica_longitudinal_batch.c
    PROPERTIES HEADER_FILE_ONLY ON)
  target_include_directories(batch_kvasnica PRIVATE ${_bgen}
    ${CMAKE_CURRENT_SOURCE_DIR}/batch ${PROJECT_SOURCE_DIR}/runtime)
  # OpenMP for the generated file's omp simd loops, as a batch program
  # gets it through brt_batch; the benchmark itself runs on one thread
  find_package(OpenMP COMPONENTS C REQUIRED)
  target_link_libraries(batch_kvasnica PRIVATE OpenMP::OpenMP_C m)
  set(_bdeps batch_kvasnica)
  foreach(m kvasnica_longitudinal tf4)
    if(m STREQUAL "tf4")
      set(_d ${CMAKE_CURRENT_SOURCE_DIR}/batch/tf4.xml)
    else()
      set(_d ${PROJECT_SOURCE_DIR}/diagrams/${m}.xml)
    endif()
    blockc_add_batch_model(NAME ${m} DIAGRAM ${_d})
    list(APPEND _bdeps ${m}_batch)
    if(CMAKE_CUDA_COMPILER)
      blockc_add_cuda_model(NAME ${m} DIAGRAM ${_d})
      list(APPEND _bdeps ${m}_cuda)
    endif()
  endforeach()
  add_custom_target(bench_batch DEPENDS ${_bdeps}
    COMMENT "batch benchmarks built; run build/bench/batch_kvasnica or bench/gpu/run.sh")
endif()

# The lookup tables' runtime (bench/lookup): ns per lookup, linear and
# bicubic spline, 1-D and 2-D, slow and random inputs, with and without
# the remembered piece.  The ppform comes from blockc's own lookup_pp.c.
#   cmake --build build --target bench_lookup && build/bench/bench_lookup
add_executable(bench_lookup lookup/bench_lookup.c)
target_include_directories(bench_lookup PRIVATE ${PROJECT_SOURCE_DIR}/runtime)
target_compile_options(bench_lookup PRIVATE -O2)
target_link_libraries(bench_lookup PRIVATE blockc_core m)

# One RK4 step of a SixDofEcef model with gravitation and atmosphere
# (bench/sixdof): NASA check case 6, diagrams/nasa/atmos_06.xml, as blockc
# generates it (the object library atmos_06_model, the project's flags)
# against the same equations written by hand (hand_ecef.c, -O2), timed
# side by side.  bench/sixdof/run.sh builds both with plain gcc at -O2
# and at -O3 -march=native.
#   cmake --build build --target bench_sixdof && build/bench/bench_sixdof
if(NOT TARGET atmos_06_model)
  blockc_add_model(NAME atmos_06 DIAGRAM ${PROJECT_SOURCE_DIR}/diagrams/nasa/atmos_06.xml)
endif()
add_executable(bench_sixdof sixdof/bench_sixdof.c sixdof/hand_ecef.c)
target_include_directories(bench_sixdof PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/sixdof)
target_compile_options(bench_sixdof PRIVATE -O2)
target_link_libraries(bench_sixdof PRIVATE atmos_06_model brt m)
