# tests/runtime/mpi/CMakeLists.txt - the MPI driver (runtime/mpi.c) on a
# hand-written two-rank model (duo.c, duo_mpi.c), run with mpirun:
#
#   runtime_mpi   mpi.sh: exact traces equal the single-process trace byte
#                 for byte, decoupled coupling is first order, wrong rank
#                 counts, mixed programs and injected faults fail fast

set(_brt_warn)
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
	set(_brt_warn -Wall -Wextra -pedantic)
endif()

add_library(brt_duo STATIC duo.c)
target_link_libraries(brt_duo PUBLIC brt)
target_include_directories(brt_duo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(brt_duo PRIVATE ${_brt_warn})
set_target_properties(brt_duo PROPERTIES C_STANDARD 99
                      C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)

# the single-process program
brt_add_model(runtime_duo duo)
target_link_libraries(runtime_duo PRIVATE brt_duo)
target_compile_options(runtime_duo PRIVATE ${_brt_warn})

# the MPI program, and one whose partition hash differs
brt_add_mpi_model(runtime_duo_mpi duo duo_mpi.c)
target_link_libraries(runtime_duo_mpi PRIVATE brt_duo)
target_compile_options(runtime_duo_mpi PRIVATE ${_brt_warn})

brt_add_mpi_model(runtime_duo_mpi_other duo duo_mpi.c)
target_link_libraries(runtime_duo_mpi_other PRIVATE brt_duo)
target_compile_options(runtime_duo_mpi_other PRIVATE ${_brt_warn})
target_compile_definitions(runtime_duo_mpi_other PRIVATE
                           DUO_PARTITION_HASH="0f0f0f0f0f0f0f0f")

add_test(NAME runtime_mpi
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/mpi.sh ${MPIEXEC_EXECUTABLE}
                 $<TARGET_FILE:runtime_duo> $<TARGET_FILE:runtime_duo_mpi>
                 $<TARGET_FILE:runtime_duo_mpi_other>
                 ${CMAKE_CURRENT_BINARY_DIR}/run)
# two ranks busy-poll two cores
set_tests_properties(runtime_mpi PROPERTIES PROCESSORS 2 TIMEOUT 300)
