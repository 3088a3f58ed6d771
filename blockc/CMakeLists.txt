# The compiler: a library of passes (also linked by the unit tests) and
# the driver.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBXML2 REQUIRED IMPORTED_TARGET libxml-2.0)

add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/schema_rng.c
  COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/diagram.rng
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/schema_rng.c
          -DNAME=blockc_schema_rng -DNAME_SRC=blockc/diagram.rng
          -P ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
  DEPENDS diagram.rng ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
  COMMENT "Embedding the diagram schema")

add_library(blockc_core STATIC
  util.c diag.c read.c check.c expr.c elaborate.c names.c sort.c rates.c blocklib.c blocks.c blocks_discrete.c
  blocks_lookup.c lookup_pp.c lookup_csv.c
  blocks_nonlinear.c blocks_env.c blocks_6dof.c need.c rk.c lanes.c body.c emit.c emit_c.c partition.c emit_mpi.c emit_batch.c dump.c verify.c
  cmd_test.c cmd_difftrace.c tracediff.c cmd_fmt.c cmd_graph.c
  ${CMAKE_CURRENT_BINARY_DIR}/schema_rng.c)
target_include_directories(blockc_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(blockc_core PUBLIC PkgConfig::LIBXML2 m)

add_executable(blockc main.c)
target_link_libraries(blockc PRIVATE blockc_core)
# The schema is one long string literal, longer than C99 promises to take.
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/schema_rng.c
  PROPERTIES COMPILE_OPTIONS -Wno-overlength-strings)
