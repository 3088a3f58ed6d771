# The compiler: a library of passes (also linked by the unit tests) and
# the driver.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBXML2 REQUIRED IMPORTED_TARGET libxml-2.0)

add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/schema_rng.c
  COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/front/diagram.rng
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/schema_rng.c
          -DNAME=blockc_schema_rng -DNAME_SRC=blockc/front/diagram.rng
          -P ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
  DEPENDS front/diagram.rng ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
  COMMENT "Embedding the diagram schema")

# The pipeline, in the order main.c runs it: the front end reads, checks
# and elaborates a diagram into a Model (names gives every C name); the
# blocks realize themselves and write their code; the passes sort, find
# rates and lane groups, verify, dump and partition; the emitters write
# the backends' C; the tools are blockc's other commands.
add_library(blockc_core STATIC
  util.c diag.c
  front/read.c front/daveml.c front/check.c front/expr.c front/elaborate.c
  front/names.c
  blocks/blocklib.c blocks/blocks.c blocks/blocks_discrete.c blocks/blocks_discrete2.c
  blocks/blocks_lookup.c blocks/lookup_pp.c blocks/lookup_csv.c
  blocks/blocks_nonlinear.c blocks/blocks_env.c blocks/blocks_6dof.c
  blocks/blocks_math.c blocks/blocks_sources.c
  blocks/blocks_logic.c blocks/blocks_continuous.c blocks/blocks_delay.c
  blocks/blocks_vector.c blocks/blocks_action.c blocks/blocks_sinks.c
  blocks/blocks_routing.c
  passes/sort.c passes/rates.c passes/lanes.c passes/need.c
  passes/partition.c passes/dump.c passes/verify.c
  emit/rk.c emit/body.c emit/emit.c emit/parts.c emit/emit_c.c emit/emit_mpi.c
  emit/emit_batch.c
  tools/cmd_test.c tools/cmd_difftrace.c tools/tracediff.c tools/cmd_fmt.c
  tools/cmd_graph.c tools/cmd_trim.c tools/cmd_linearize.c tools/driver.c
  tools/process.c
  tools/cmd_importdml.c
  ${CMAKE_CURRENT_BINARY_DIR}/schema_rng.c)
target_include_directories(blockc_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(blockc_core PUBLIC PkgConfig::LIBXML2 m)

add_executable(blockc main.c)
target_link_libraries(blockc PRIVATE blockc_core)
# The schema is one long string literal, longer than C99 promises to take.
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/schema_rng.c
  PROPERTIES COMPILE_OPTIONS -Wno-overlength-strings)
