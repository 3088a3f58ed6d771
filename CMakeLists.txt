cmake_minimum_required(VERSION 3.18)
project(blockc VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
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
