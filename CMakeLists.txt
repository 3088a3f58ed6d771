cmake_minimum_required(VERSION 3.18)
project(blockc VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
# compile_commands.json: for clang-tidy (scripts/lint.sh) and editors
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options($<$<COMPILE_LANGUAGE:C>:-Wall> $<$<COMPILE_LANGUAGE:C>:-Wextra>
                    $<$<COMPILE_LANGUAGE:C>:-pedantic>)

# The CUDA target's programs (--target cuda) need nvcc; without it the
# rest builds and the CUDA tests are left out.  sm_75 is the oldest
# architecture CUDA 13 builds for, sm_90 the H100.
include(CheckLanguage)
check_language(CUDA)
if(CMAKE_CUDA_COMPILER)
  if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
    set(CMAKE_CUDA_ARCHITECTURES 75 90)
  endif()
  enable_language(CUDA)
  find_package(CUDAToolkit)
else()
  message(STATUS "blockc: no CUDA compiler; the cuda target's programs are not built")
endif()

include(CTest)

add_subdirectory(blockc)
add_subdirectory(runtime)

# `blockc test` builds models itself: the compiler CMake found and, for a
# blockc that runs where it was built, the runtime's paths.  (An installed
# blockc finds the runtime beside itself.)
string(JOIN " " _blockc_link ${BRT_LINK_LIBRARIES} -lm)
string(JOIN " " _blockc_trim_link ${BRT_TRIM_LINK_LIBRARIES})
target_compile_definitions(blockc_core PRIVATE
  BLOCKC_VERSION="${PROJECT_VERSION}"
  BLOCKC_CC="${CMAKE_C_COMPILER}"
  BLOCKC_BUILD_INCLUDE="${PROJECT_SOURCE_DIR}/runtime"
  BLOCKC_BUILD_LIBDIR="$<TARGET_FILE_DIR:brt>"
  BLOCKC_LINK="${_blockc_link}"
  BLOCKC_TRIM_LINK="${_blockc_trim_link}")
add_dependencies(blockc brt brt_batch brt_trim)

# cmake --install: the compiler, the runtime (libraries, headers, main()
# templates) and find_package(Blockc) for a user's project.
install(TARGETS blockc RUNTIME DESTINATION bin)
install(TARGETS brt brt_batch brt_trim ARCHIVE DESTINATION lib)
# the MPI driver when MPI was found: blockc_add_mpi_model links it (the
# CUDA programs need no library of their own: brt_batch, the headers and
# the toolkit's cudart)
if(TARGET brt_mpi)
  install(TARGETS brt_mpi ARCHIVE DESTINATION lib)
endif()
file(GLOB _brt_headers ${PROJECT_SOURCE_DIR}/runtime/*.h
     ${PROJECT_SOURCE_DIR}/runtime/*.cuh)
install(FILES ${_brt_headers} DESTINATION include/blockc)
set(BRT_LINK_LIBRARIES_LIST "${BRT_LINK_LIBRARIES}")
configure_file(cmake/BlockcConfig.cmake.in
               ${PROJECT_BINARY_DIR}/BlockcConfig.cmake @ONLY)
install(FILES cmake/Blockc.cmake ${PROJECT_BINARY_DIR}/BlockcConfig.cmake
        runtime/model_main.c.in runtime/batch_main.c.in runtime/mpi_main.c.in
        DESTINATION lib/cmake/blockc)

# blockc_add_model() and blockc_add_trace_test(), as a user's project uses them.
set(BLOCKC_EXECUTABLE $<TARGET_FILE:blockc>)
include(cmake/Blockc.cmake)

add_subdirectory(diagrams)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench EXCLUDE_FROM_ALL)
endif()
