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
