# Blockc.cmake - build executables from block diagrams.
#
#   blockc_add_model(NAME <model> DIAGRAM <file.xml> [OUTPUT_DIR <dir>]
#                    [SOLVERS <list>] [PARTS <n>] [DEPENDS <file>...])
#
# Generates <dir>/<model>.c and <model>.h from the diagram with blockc
# whenever the diagram (or blockc) changes, and builds the executable
# <model> from them, a two-line main() and the blockc runtime (target brt).
# A big model's functions go in PARTS further files (blockc --parts; by
# default one per 2500 blocks of the diagram, none below 5000) that
# compile in parallel.  NAME must be the diagram's name attribute (read
# when CMake configures: another name stops it, naming both, since blockc
# names its files after the diagram).  The generated sources are
# also available to other targets as the object library <model>_model.
# DEPENDS names further files the code is made from (the CSV table files
# of lookup blocks), so that changing one regenerates it too; the MPI
# and batch functions below take it as well.
#
#   blockc_add_trace_test(NAME <test> DIAGRAM <file.xml> GOLDEN <file.csv>
#                         [ATOL <a>] [RTOL <r>] [SHIFT <s>] [TUBE]
#                         [COLUMNS <name>=<atol>[,<rtol>]...]
#                         [TARGET c|batch] [ARGS <run option>...])
#
# Adds a ctest test that runs `blockc test`: generates the diagram's C,
# builds it, runs it (with ARGS, e.g. --decimate 10) and compares its
# trace with GOLDEN within the tolerances.  Make or refresh the golden
# file with `blockc test <file.xml> --golden <file.csv> --update`; it
# records the diagram's canonical hash, so a test whose diagram changed
# since says so.
#
# Every function below takes SOLVERS <list> ("rk4,dp5" or all): the
# fixed-step methods to generate beside the diagram's (blockc --solvers;
# a run's --solver must name one of them).  BLOCKC_SOLVERS, when set, is
# the default for the functions called in its scope.
#
# Set BLOCKC_EXECUTABLE to the blockc to use (this project sets it to its
# own build of blockc; find_package(Blockc) to the installed one).

if(NOT DEFINED BLOCKC_EXECUTABLE)
  find_program(BLOCKC_EXECUTABLE blockc REQUIRED)
endif()
# the main() templates: beside this file once installed, else in the tree
if(EXISTS ${CMAKE_CURRENT_LIST_DIR}/model_main.c.in)
  set(_blockc_templates ${CMAKE_CURRENT_LIST_DIR})
else()
  set(_blockc_templates ${CMAKE_CURRENT_LIST_DIR}/../runtime)
endif()
set(BLOCKC_MAIN_TEMPLATE ${_blockc_templates}/model_main.c.in)

# --solvers for blockc from the SOLVERS argument, else BLOCKC_SOLVERS.
macro(_blockc_solvers out)
  set(${out})
  if(BM_SOLVERS)
    set(${out} --solvers ${BM_SOLVERS})
  elseif(BLOCKC_SOLVERS)
    set(${out} --solvers ${BLOCKC_SOLVERS})
  endif()
endmacro()

# Stops configuring when the diagram's name attribute (its <diagram
# name="...">, read when CMake configures; comments skipped) is not
# NAME: blockc names the files it writes after the diagram, so the build
# would look for files that are never made.  A diagram made at build time,
# or one whose name cannot be read here, is left to blockc.
function(_blockc_check_name fn name diagram)
  if(NOT EXISTS ${diagram} OR IS_DIRECTORY ${diagram})
    return()
  endif()
  file(READ ${diagram} text LIMIT 1048576)
  # each comment becomes its line breaks, so that lines keep their numbers
  string(FIND "${text}" "<!--" a)
  while(a GREATER -1)
    string(SUBSTRING "${text}" ${a} -1 rest)
    string(FIND "${rest}" "-->" e)
    if(e LESS 0)
      return()   # an unclosed comment: blockc reports it
    endif()
    math(EXPR e "${e} + 3")
    string(SUBSTRING "${rest}" 0 ${e} comment)
    string(REGEX REPLACE "[^\n]" "" comment "${comment}")
    string(SUBSTRING "${text}" 0 ${a} head)
    string(SUBSTRING "${rest}" ${e} -1 rest)
    set(text "${head}${comment}${rest}")
    string(FIND "${text}" "<!--" a)
  endwhile()
  string(REGEX MATCH "<diagram[ \t\r\n][^>]*" tag "${text}")
  if(NOT tag)
    return()
  endif()
  if(tag MATCHES "[ \t\r\n]name[ \t\r\n]*=[ \t\r\n]*\"([^\"]*)\"")
    set(dname "${CMAKE_MATCH_1}")
  elseif(tag MATCHES "[ \t\r\n]name[ \t\r\n]*=[ \t\r\n]*'([^']*)'")
    set(dname "${CMAKE_MATCH_1}")
  else()
    return()
  endif()
  if(dname STREQUAL name)
    return()
  endif()
  string(FIND "${text}" "${tag}" at)
  string(SUBSTRING "${text}" 0 ${at} head)
  string(REGEX REPLACE "[^\n]" "" head "${head}")
  string(LENGTH "${head}" line)
  math(EXPR line "${line} + 1")
  message(FATAL_ERROR "${diagram}:${line}: error: ${fn}(NAME ${name}): the "
    "diagram is named '${dname}', not '${name}'; blockc writes ${dname}.c "
    "and ${dname}.h.  Give NAME ${dname}, or rename the diagram "
    "(<diagram name=\"${name}\">).")
endfunction()

# A big model's functions are written in parts (blockc --parts), in
# files of their own that build in parallel: one per 2500 blocks, up to
# 64, counted in the diagram's text when CMake configures (a change to
# the diagram configures again).  Sets parts (blockc's option) and
# partsrc (the files it writes) from BM_PARTS, else that count.
macro(_blockc_parts diagram)
  if(NOT DEFINED BM_PARTS AND NOT EXISTS ${diagram})
    set(BM_PARTS 0)   # a diagram made at build time: one file
  endif()
  if(NOT DEFINED BM_PARTS)
    file(STRINGS ${diagram} _blocks REGEX "<block([ >]|$)")
    list(LENGTH _blocks _n)
    math(EXPR BM_PARTS "${_n} / 2500")
    if(BM_PARTS GREATER 64)
      set(BM_PARTS 64)
    endif()
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${diagram})
  endif()
  set(parts)
  set(partsrc)
  if(BM_PARTS GREATER 1)
    set(parts --parts ${BM_PARTS})
    list(APPEND partsrc ${BM_OUTPUT_DIR}/${BM_NAME}_private.h)
    foreach(i RANGE 1 ${BM_PARTS})
      list(APPEND partsrc ${BM_OUTPUT_DIR}/${BM_NAME}_part${i}.c)
    endforeach()
  endif()
endmacro()

function(blockc_add_model)
  cmake_parse_arguments(BM "" "NAME;DIAGRAM;OUTPUT_DIR;SOLVERS;PARTS" "DEPENDS" ${ARGN})
  _blockc_solvers(solvers)
  if(NOT BM_NAME OR NOT BM_DIAGRAM)
    message(FATAL_ERROR "blockc_add_model needs NAME and DIAGRAM")
  endif()
  get_filename_component(diagram ${BM_DIAGRAM} ABSOLUTE)
  _blockc_check_name(blockc_add_model ${BM_NAME} ${diagram})
  if(NOT BM_OUTPUT_DIR)
    set(BM_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/${BM_NAME}_gen)
  endif()
  file(MAKE_DIRECTORY ${BM_OUTPUT_DIR})
  set(src ${BM_OUTPUT_DIR}/${BM_NAME}.c)
  set(hdr ${BM_OUTPUT_DIR}/${BM_NAME}.h)
  _blockc_parts(${diagram})
  set(deps ${diagram})
  foreach(f ${BM_DEPENDS})
    get_filename_component(f ${f} ABSOLUTE)
    list(APPEND deps ${f})
  endforeach()
  if(TARGET blockc)
    list(APPEND deps blockc)
  endif()
  add_custom_command(
    OUTPUT ${src} ${hdr} ${partsrc}
    COMMAND ${BLOCKC_EXECUTABLE} ${solvers} ${parts} ${diagram} -o ${BM_OUTPUT_DIR}
    DEPENDS ${deps}
    COMMENT "blockc ${BM_DIAGRAM}"
    VERBATIM)
  set(BLOCKC_MODEL ${BM_NAME})
  configure_file(${BLOCKC_MAIN_TEMPLATE} ${BM_OUTPUT_DIR}/${BM_NAME}_main.c @ONLY)
  add_library(${BM_NAME}_model OBJECT ${src} ${hdr} ${partsrc})
  target_include_directories(${BM_NAME}_model PUBLIC ${BM_OUTPUT_DIR})
  target_link_libraries(${BM_NAME}_model PUBLIC brt)
  add_executable(${BM_NAME} ${BM_OUTPUT_DIR}/${BM_NAME}_main.c)
  target_link_libraries(${BM_NAME} PRIVATE ${BM_NAME}_model brt)
endfunction()

#   blockc_add_mpi_model(NAME <model> DIAGRAM <file.xml>
#                        [EXECUTABLE <target>] [RANKS <n>] [OUTPUT_DIR <dir>]
#                        [SOLVERS <list>] [PARTS <n>] [DEPENDS <file>...]
#                        [OPTIONS <blockc option>...])
#
# The same model partitioned over MPI ranks: `blockc --target mpi` writes
# <model>.h, <model>.c and <model>_mpi.c, and the executable <target>
# (default <model>_mpi) runs them with the runtime's MPI driver (target
# brt_mpi).  Without RANKS the diagram's partition attributes decide;
# RANKS n has blockc choose over n ranks.  PARTS is blockc_add_model's
# (a big model's parts in files of their own); OPTIONS are further
# blockc options (--split-blocks N).  Does nothing but say so when the
# runtime was configured without MPI.
set(BLOCKC_MPI_MAIN_TEMPLATE ${_blockc_templates}/mpi_main.c.in)

function(blockc_add_mpi_model)
  cmake_parse_arguments(BM "" "NAME;DIAGRAM;EXECUTABLE;RANKS;OUTPUT_DIR;SOLVERS;PARTS" "DEPENDS;OPTIONS" ${ARGN})
  _blockc_solvers(solvers)
  if(NOT BM_NAME OR NOT BM_DIAGRAM)
    message(FATAL_ERROR "blockc_add_mpi_model needs NAME and DIAGRAM")
  endif()
  if(NOT BM_EXECUTABLE)
    set(BM_EXECUTABLE ${BM_NAME}_mpi)
  endif()
  get_filename_component(diagram ${BM_DIAGRAM} ABSOLUTE)
  _blockc_check_name(blockc_add_mpi_model ${BM_NAME} ${diagram})
  if(NOT TARGET brt_mpi)
    message(STATUS "blockc: no MPI, so no ${BM_EXECUTABLE}")
    return()
  endif()
  if(NOT BM_OUTPUT_DIR)
    set(BM_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/${BM_EXECUTABLE}_gen)
  endif()
  file(MAKE_DIRECTORY ${BM_OUTPUT_DIR})
  set(src ${BM_OUTPUT_DIR}/${BM_NAME}.c)
  set(hdr ${BM_OUTPUT_DIR}/${BM_NAME}.h)
  set(msrc ${BM_OUTPUT_DIR}/${BM_NAME}_mpi.c)
  set(ranks)
  if(BM_RANKS)
    set(ranks --ranks ${BM_RANKS})
  endif()
  _blockc_parts(${diagram})
  # and the ranks' functions' parts, in as many files of their own
  if(BM_PARTS GREATER 1)
    list(APPEND partsrc ${BM_OUTPUT_DIR}/${BM_NAME}_mpi_private.h)
    foreach(i RANGE 1 ${BM_PARTS})
      list(APPEND partsrc ${BM_OUTPUT_DIR}/${BM_NAME}_mpi_part${i}.c)
    endforeach()
  endif()
  set(deps ${diagram})
  foreach(f ${BM_DEPENDS})
    get_filename_component(f ${f} ABSOLUTE)
    list(APPEND deps ${f})
  endforeach()
  if(TARGET blockc)
    list(APPEND deps blockc)
  endif()
  add_custom_command(
    OUTPUT ${src} ${hdr} ${msrc} ${partsrc}
    COMMAND ${BLOCKC_EXECUTABLE} -q --target mpi ${ranks} ${solvers} ${parts}
            ${BM_OPTIONS} ${diagram} -o ${BM_OUTPUT_DIR}
    DEPENDS ${deps}
    COMMENT "blockc --target mpi ${BM_DIAGRAM}"
    VERBATIM)
  set(BLOCKC_MODEL ${BM_NAME})
  configure_file(${BLOCKC_MPI_MAIN_TEMPLATE}
                 ${BM_OUTPUT_DIR}/${BM_NAME}_mpi_main.c @ONLY)
  add_executable(${BM_EXECUTABLE} ${BM_OUTPUT_DIR}/${BM_NAME}_mpi_main.c
                 ${src} ${hdr} ${msrc} ${partsrc})
  target_include_directories(${BM_EXECUTABLE} PRIVATE ${BM_OUTPUT_DIR})
  target_link_libraries(${BM_EXECUTABLE} PRIVATE brt_mpi brt)
  set_target_properties(${BM_EXECUTABLE} PROPERTIES C_STANDARD 99
                        C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
endfunction()

#   blockc_add_batch_model(NAME <model> DIAGRAM <file.xml> [EXECUTABLE <target>]
#                          [NATIVE] [OPTIONS <blockc option>...])
#   blockc_add_cuda_model(NAME <model> DIAGRAM <file.xml> [EXECUTABLE <target>]
#                         [OPTIONS <blockc option>...])
#
# The model over many instances: `blockc --target batch` writes
# <model>_batch.c (CPU cores, OpenMP), `--target cuda` <model>_cuda.cu (a
# GPU, one thread per instance); each includes the single-process
# <model>.c.  The executable (default <model>_batch, <model>_cuda) runs
# them with the runtime's batch driver (target brt_batch).  Does nothing
# but say so without brt_batch, or, for cuda, without a CUDA compiler.
#
# NATIVE, or the cache variable BLOCKC_BATCH_NATIVE=ON for every batch
# target, compiles the batch executable's own sources (the generated
# kernel with the model it includes, and its main()) with -O3
# -march=native, after the build type's flags, so they win over its -O.
# The program then runs only on CPUs like the one that built it.  The
# runtime library brt_batch keeps its own flags.  GCC and Clang only;
# other compilers get the build type's flags and a message.
option(BLOCKC_BATCH_NATIVE
       "blockc: build every batch model with -O3 -march=native" OFF)

function(_blockc_batch_like target suffix)
  cmake_parse_arguments(BM "NATIVE" "NAME;DIAGRAM;EXECUTABLE;OUTPUT_DIR;SOLVERS" "DEPENDS;OPTIONS" ${ARGN})
  _blockc_solvers(solvers)
  if(NOT BM_NAME OR NOT BM_DIAGRAM)
    message(FATAL_ERROR "blockc_add_${target}_model needs NAME and DIAGRAM")
  endif()
  if(BM_NATIVE AND NOT target STREQUAL "batch")
    message(FATAL_ERROR "blockc_add_${target}_model: NATIVE is for batch models")
  endif()
  if(NOT BM_EXECUTABLE)
    set(BM_EXECUTABLE ${BM_NAME}_${target})
  endif()
  get_filename_component(diagram ${BM_DIAGRAM} ABSOLUTE)
  _blockc_check_name(blockc_add_${target}_model ${BM_NAME} ${diagram})
  if(NOT TARGET brt_batch)
    message(STATUS "blockc: no batch runtime, so no ${BM_EXECUTABLE}")
    return()
  endif()
  if(target STREQUAL "cuda" AND NOT CMAKE_CUDA_COMPILER)
    message(STATUS "blockc: no CUDA compiler, so no ${BM_EXECUTABLE}")
    return()
  endif()
  if(NOT BM_OUTPUT_DIR)
    set(BM_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/${BM_EXECUTABLE}_gen)
  endif()
  file(MAKE_DIRECTORY ${BM_OUTPUT_DIR})
  set(src ${BM_OUTPUT_DIR}/${BM_NAME}.c)
  set(hdr ${BM_OUTPUT_DIR}/${BM_NAME}.h)
  set(bsrc ${BM_OUTPUT_DIR}/${BM_NAME}_${suffix})
  set(deps ${diagram})
  foreach(f ${BM_DEPENDS})
    get_filename_component(f ${f} ABSOLUTE)
    list(APPEND deps ${f})
  endforeach()
  if(TARGET blockc)
    list(APPEND deps blockc)
  endif()
  add_custom_command(
    OUTPUT ${src} ${hdr} ${bsrc}
    COMMAND ${BLOCKC_EXECUTABLE} --target ${target} ${solvers} ${BM_OPTIONS}
            ${diagram} -o ${BM_OUTPUT_DIR}
    DEPENDS ${deps}
    COMMENT "blockc --target ${target} ${BM_DIAGRAM}"
    VERBATIM)
  set(BLOCKC_MODEL ${BM_NAME})
  configure_file(${BLOCKC_BATCH_MAIN_TEMPLATE}
                 ${BM_OUTPUT_DIR}/${BM_NAME}_${target}_main.c @ONLY)
  # <model>.c is compiled as part of ${bsrc}, which includes it
  set_source_files_properties(${src} PROPERTIES HEADER_FILE_ONLY ON)
  add_executable(${BM_EXECUTABLE} ${BM_OUTPUT_DIR}/${BM_NAME}_${target}_main.c
                 ${bsrc} ${src} ${hdr})
  target_include_directories(${BM_EXECUTABLE} PRIVATE ${BM_OUTPUT_DIR})
  target_link_libraries(${BM_EXECUTABLE} PRIVATE brt_batch brt)
  set_target_properties(${BM_EXECUTABLE} PROPERTIES C_STANDARD 99
                        C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  if(target STREQUAL "batch" AND (BM_NATIVE OR BLOCKC_BATCH_NATIVE))
    if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
      target_compile_options(${BM_EXECUTABLE} PRIVATE
        $<$<COMPILE_LANGUAGE:C>:-O3> $<$<COMPILE_LANGUAGE:C>:-march=native>)
    else()
      message(STATUS "blockc: ${BM_EXECUTABLE}: NATIVE needs GCC or Clang, "
                     "not ${CMAKE_C_COMPILER_ID}; built with the build type's flags")
    endif()
  endif()
  if(target STREQUAL "cuda")
    # libstdc++'s constexpr fmin/fmax, called from __host__ __device__ code
    target_compile_options(${BM_EXECUTABLE} PRIVATE
      $<$<COMPILE_LANGUAGE:CUDA>:--expt-relaxed-constexpr>)
    if(NOT TARGET CUDA::cudart)
      find_package(CUDAToolkit REQUIRED)   # a user's project: not found yet
    endif()
    target_link_libraries(${BM_EXECUTABLE} PRIVATE CUDA::cudart)
  endif()
endfunction()

set(BLOCKC_BATCH_MAIN_TEMPLATE ${_blockc_templates}/batch_main.c.in)

function(blockc_add_batch_model)
  _blockc_batch_like(batch batch.c ${ARGN})
endfunction()

function(blockc_add_cuda_model)
  _blockc_batch_like(cuda cuda.cu ${ARGN})
endfunction()

function(blockc_add_trace_test)
  cmake_parse_arguments(BT "TUBE" "NAME;DIAGRAM;GOLDEN;ATOL;RTOL;SHIFT;TARGET"
                        "COLUMNS;ARGS" ${ARGN})
  if(NOT BT_NAME OR NOT BT_DIAGRAM OR NOT BT_GOLDEN)
    message(FATAL_ERROR "blockc_add_trace_test needs NAME, DIAGRAM and GOLDEN")
  endif()
  get_filename_component(diagram ${BT_DIAGRAM} ABSOLUTE)
  get_filename_component(golden ${BT_GOLDEN} ABSOLUTE)
  set(opts)
  foreach(o ATOL RTOL SHIFT TARGET)
    if(DEFINED BT_${o})
      string(TOLOWER ${o} flag)
      list(APPEND opts --${flag} ${BT_${o}})
    endif()
  endforeach()
  foreach(c ${BT_COLUMNS})
    list(APPEND opts --col ${c})
  endforeach()
  if(BT_TUBE)
    list(APPEND opts --tube)
  endif()
  if(BT_ARGS)
    list(APPEND opts -- ${BT_ARGS})
  endif()
  add_test(NAME ${BT_NAME}
    COMMAND ${BLOCKC_EXECUTABLE} test ${diagram} --golden ${golden} ${opts})
endfunction()
