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
	dtoa.c
	input.c
	main.c
	paramfile.c
	realtime.c
	simulate.c
	tofile.c
	trace.c
	util.c
)
target_include_directories(brt PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(brt PRIVATE ${BRT_SUNDIALS_INCLUDE_DIR})
target_link_libraries(brt PUBLIC ${_brt_sundials} m)
# --format mat (mat.c): with libmatio where it is found, unless
# -DBRT_MATIO=OFF
option(BRT_MATIO "MAT-file traces (--format mat) with libmatio" ON)
find_package(PkgConfig QUIET)
set(BRT_MATIO_FOUND FALSE)
if(BRT_MATIO AND PkgConfig_FOUND)
	pkg_check_modules(BRT_MATIO QUIET IMPORTED_TARGET matio)
endif()
set(_brt_matio)
if(BRT_MATIO_FOUND)
	target_sources(brt PRIVATE mat.c)
	target_compile_definitions(brt PRIVATE BRT_HAVE_MATIO)
	target_link_libraries(brt PRIVATE PkgConfig::BRT_MATIO)
	set(_brt_matio ${BRT_MATIO_LINK_LIBRARIES})
	target_link_libraries(brt PUBLIC ${_brt_matio})
else()
	message(STATUS "brt: libmatio not found or BRT_MATIO off; --format mat "
	               "(MAT-file traces) is refused at run time (Debian: "
	               "libmatio-dev)")
endif()
# for the tests: whether this runtime has --format mat
if(BRT_MATIO_FOUND)
	set(BRT_HAVE_MATIO ON CACHE INTERNAL "")
else()
	set(BRT_HAVE_MATIO OFF CACHE INTERNAL "")
endif()
# what `blockc test` links a model with, beside libbrt.a
set(BRT_LINK_LIBRARIES ${_brt_sundials} ${_brt_matio} CACHE INTERNAL "")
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

# brt_mpi: the MPI driver (mpi.c, brt_mpi.h), built when MPI is found;
# without MPI the rest of the project builds as before and callers skip
# their MPI models with if(TARGET brt_mpi).
find_package(MPI COMPONENTS C)
if(MPI_C_FOUND)
	add_library(brt_mpi STATIC mpi.c)
	target_link_libraries(brt_mpi PUBLIC brt MPI::MPI_C)
	set_target_properties(brt_mpi PROPERTIES C_STANDARD 99
	                      C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
	if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
		target_compile_options(brt_mpi PRIVATE -Wall -Wextra -pedantic)
	endif()
else()
	message(STATUS "brt: MPI (C) not found; brt_mpi and the MPI models "
	               "are skipped (Debian: libopenmpi-dev)")
endif()

# brt_add_mpi_model(<target> <model> <sources>...)
#
# brt_add_model() for a partitioned model: <sources> define, besides the
# model, `const brt_Partition <model>_partition` (<model>_mpi.c from
# `blockc --target mpi`).  The main() is written from mpi_main.c.in and
# calls brt_mpi_main(); run the program with mpirun -np <ranks>.  Guard
# the call with if(TARGET brt_mpi): without MPI there is no brt_mpi.
function(brt_add_mpi_model target model)
	if(NOT TARGET brt_mpi)
		message(FATAL_ERROR "brt_add_mpi_model(${target}): MPI was not "
		                    "found; guard the call with if(TARGET brt_mpi)")
	endif()
	set(_main ${CMAKE_CURRENT_BINARY_DIR}/${target}_mpi_main.c)
	set(BLOCKC_MODEL ${model})
	configure_file(${CMAKE_CURRENT_FUNCTION_LIST_DIR}/mpi_main.c.in
	               ${_main} @ONLY)
	add_executable(${target} ${_main} ${ARGN})
	target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
	target_link_libraries(${target} PRIVATE brt_mpi)
	set_target_properties(${target} PROPERTIES C_STANDARD 99
	                      C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
endfunction()

# brt_batch: the batch driver (batch.c, brt_batch.h) for `blockc --target
# batch` and `--target cuda`.  With OpenMP it spreads the instances over
# the CPU's threads; without, it builds and runs them on one thread.
find_package(OpenMP COMPONENTS C)
add_library(brt_batch STATIC batch.c)
target_link_libraries(brt_batch PUBLIC brt)
if(OpenMP_C_FOUND)
	target_link_libraries(brt_batch PUBLIC OpenMP::OpenMP_C)
else()
	message(STATUS "brt: OpenMP (C) not found; brt_batch runs its "
	               "instances on one thread")
endif()
set_target_properties(brt_batch PROPERTIES C_STANDARD 99
                      C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
	target_compile_options(brt_batch PRIVATE -Wall -Wextra -pedantic)
endif()

# brt_add_batch_model(<target> <model> <sources>...)
#
# Builds batch executable <target> of a model: <sources> define `const
# brt_Batch <model>_batch` (<model>_batch.c from `blockc --target batch`,
# which includes <model>.c itself).  The main() is written from
# batch_main.c.in and calls brt_batch_main().
function(brt_add_batch_model target model)
	set(_main ${CMAKE_CURRENT_BINARY_DIR}/${target}_batch_main.c)
	set(BLOCKC_MODEL ${model})
	configure_file(${CMAKE_CURRENT_FUNCTION_LIST_DIR}/batch_main.c.in
	               ${_main} @ONLY)
	add_executable(${target} ${_main} ${ARGN})
	target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
	target_link_libraries(${target} PRIVATE brt_batch)
	set_target_properties(${target} PROPERTIES C_STANDARD 99
	                      C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
endfunction()

# brt_trim: the drivers of `blockc trim` and `blockc linearize` (trim.c,
# linearize.c, oppoint.c; brt_trim.h), on LAPACK for least squares and
# eigenvalues (brt_linalg.c).
find_package(LAPACK)
if(NOT LAPACK_FOUND)
	message(FATAL_ERROR "brt: LAPACK not found (Debian: liblapack-dev)")
endif()
add_library(brt_trim STATIC oppoint.c trim.c linearize.c brt_linalg.c)
target_link_libraries(brt_trim PUBLIC brt ${LAPACK_LIBRARIES} m)
# what `blockc trim` and `linearize` link their driver with, beside it
set(BRT_TRIM_LINK_LIBRARIES ${LAPACK_LIBRARIES} CACHE INTERNAL "")
set_target_properties(brt_trim PROPERTIES C_STANDARD 99
                      C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
	target_compile_options(brt_trim PRIVATE -Wall -Wextra -pedantic)
endif()
