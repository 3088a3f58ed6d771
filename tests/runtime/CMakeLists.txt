# tests/runtime/CMakeLists.txt - the runtime's tests, on a hand-written
# model (osc.c) that follows brt_model.h as generated code would:
#
#   runtime_unit  Check unit tests of the runtime's pieces (test_runtime.c)
#   runtime_cli   the osc executable run from the shell (cli.sh)
#   runtime_faults  the same under faults: NaN, write errors, signals,
#                 overruns, bad input files (faults.sh)

find_package(PkgConfig REQUIRED)
pkg_check_modules(CHECK REQUIRED IMPORTED_TARGET check)

set(_brt_warn)
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
	set(_brt_warn -Wall -Wextra -pedantic)
endif()

add_library(brt_osc STATIC osc.c)
target_link_libraries(brt_osc PUBLIC brt)
target_include_directories(brt_osc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(brt_osc PRIVATE ${_brt_warn})
set_target_properties(brt_osc PROPERTIES C_STANDARD 99
                      C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)

brt_add_model(runtime_osc osc)
target_link_libraries(runtime_osc PRIVATE brt_osc)
target_compile_options(runtime_osc PRIVATE ${_brt_warn})

add_executable(test_runtime test_runtime.c)
target_link_libraries(test_runtime PRIVATE brt_osc PkgConfig::CHECK)
target_compile_definitions(test_runtime PRIVATE
                           TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}")
target_compile_options(test_runtime PRIVATE ${_brt_warn})
if(BRT_HAVE_MATIO)
	target_compile_definitions(test_runtime PRIVATE BRT_HAVE_MATIO)
endif()
set_target_properties(test_runtime PROPERTIES C_STANDARD 99
                      C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)

add_test(NAME runtime_unit COMMAND test_runtime)
add_test(NAME runtime_cli
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli.sh $<TARGET_FILE:runtime_osc>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli)
add_test(NAME runtime_faults
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/faults.sh $<TARGET_FILE:runtime_osc>
                 ${CMAKE_CURRENT_BINARY_DIR}/faults)
# A decimated trace is the full trace's rows (the runner computes outputs
# only for the rows it writes): generated models with discrete states,
# lookup tables and continuous states.
add_test(NAME runtime_decimate
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/decimate.sh
                 $<TARGET_FILE:digital_pid> $<TARGET_FILE:f16>
                 $<TARGET_FILE:kvasnica_longitudinal>)

# brt_dtoa (dtoa.c) against glibc's printf and strtod: shortest, round
# trip and layout over edge cases and 500 000 random bit patterns (more:
# test_dtoa N); the same with the products in 32-bit halves that
# compilers without __int128 get; and dtoa_table.inc as dtoa_table.py writes it.
add_executable(test_dtoa test_dtoa.c)
target_link_libraries(test_dtoa PRIVATE brt m)
add_executable(test_dtoa_portable test_dtoa.c ${PROJECT_SOURCE_DIR}/runtime/dtoa.c)
target_include_directories(test_dtoa_portable PRIVATE ${PROJECT_SOURCE_DIR}/runtime)
target_compile_definitions(test_dtoa_portable PRIVATE BRT_DTOA_PORTABLE)
target_link_libraries(test_dtoa_portable PRIVATE m)
foreach(t test_dtoa test_dtoa_portable)
	target_compile_options(${t} PRIVATE ${_brt_warn})
	set_target_properties(${t} PROPERTIES C_STANDARD 99
	                      C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
endforeach()
add_test(NAME runtime_dtoa COMMAND test_dtoa 500000)
add_test(NAME runtime_dtoa_portable COMMAND test_dtoa_portable 100000)
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
	add_test(NAME runtime_dtoa_table
	         COMMAND sh -c "\"$1\" \"$2/dtoa_table.py\" | cmp - \"$2/dtoa_table.inc\""
	                 sh ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/runtime)
endif()

# --signals and --format (formats.sh), MAT-files read back by SciPy
# (matcheck.py) where the runtime has libmatio; 77: no SciPy
if(BRT_HAVE_MATIO)
	set(_have_matio 1)
else()
	set(_have_matio 0)
endif()
add_test(NAME runtime_formats
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/formats.sh $<TARGET_FILE:runtime_osc>
                 ${CMAKE_CURRENT_BINARY_DIR}/formats ${_have_matio})
set_tests_properties(runtime_formats PROPERTIES SKIP_RETURN_CODE 77)

if(TARGET brt_mpi)
	add_subdirectory(mpi)
endif()

add_subdirectory(batch)

# Only the methods asked for are generated, and a run refuses the others
# (solvers.sh, on a generated model built by blockc test).
add_test(NAME runtime_solvers
	COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/solvers.sh $<TARGET_FILE:blockc>
	        ${PROJECT_SOURCE_DIR}/diagrams/mass_spring_damper.xml
	        ${CMAKE_CURRENT_BINARY_DIR}/solvers)

