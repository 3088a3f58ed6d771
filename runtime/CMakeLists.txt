# runtime/CMakeLists.txt - brt, the runtime a generated model links
# against to become an executable, and brt_add_model() to build one.

find_path(BRT_SUNDIALS_INCLUDE_DIR cvode/cvode.h)
set(_brt_sundials)
foreach(_lib sundials_cvode sundials_nvecserial sundials_sunlinsoldense
             sundials_sunmatrixdense)
	find_library(BRT_${_lib}_LIBRARY ${_lib})
	if(NOT BRT_${_lib}_LIBRARY)
		message(FATAL_ERROR "brt: lib${_lib} not found (Debian: libsundials-dev)")
	endif()
	list(APPEND _brt_sundials ${BRT_${_lib}_LIBRARY})
endforeach()
if(NOT BRT_SUNDIALS_INCLUDE_DIR)
	message(FATAL_ERROR "brt: cvode/cvode.h not found (Debian: libsundials-dev)")
endif()

add_library(brt STATIC
	args.c
	cvode.c
	input.c
	main.c
	realtime.c
	simulate.c
	trace.c
	util.c
)
target_include_directories(brt PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(brt PRIVATE ${BRT_SUNDIALS_INCLUDE_DIR})
target_link_libraries(brt PUBLIC ${_brt_sundials} m)
set_target_properties(brt PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                                     C_EXTENSIONS OFF)
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
	target_compile_options(brt PRIVATE -Wall -Wextra -pedantic)
endif()

# brt_add_model(<target> <model> <sources>...)
#
# Builds executable <target> from a model's C sources: <model>.h must
# declare `extern const brt_Model <model>_model;` and lie in the source
# directory of the caller or on the include path of <sources>.  The main()
# is written from model_main.c.in.
function(brt_add_model target model)
	set(_main ${CMAKE_CURRENT_BINARY_DIR}/${model}_main.c)
	set(BLOCKC_MODEL ${model})
	configure_file(${CMAKE_CURRENT_FUNCTION_LIST_DIR}/model_main.c.in
	               ${_main} @ONLY)
	add_executable(${target} ${_main} ${ARGN})
	target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
	target_link_libraries(${target} PRIVATE brt)
	set_target_properties(${target} PROPERTIES C_STANDARD 99
	                      C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
endfunction()
