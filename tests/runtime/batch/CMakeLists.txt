# tests/runtime/batch/CMakeLists.txt - the batch driver (runtime/batch.c)
# on the hand-written oscillator (../osc.c) with a hand-written batch
# descriptor (osc_batch.c, as `blockc --target batch` would write it):
#
#   runtime_batch   batch.sh: every instance's final outputs and trace
#                   equal the single process's (runtime_osc) bit for bit;
#                   --params, --sweep, --random, --threads, --stats, the
#                   GPU path (a fake GPU: osc_fakegpu.c) and bad command
#                   lines

set(_brt_warn)
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
	set(_brt_warn -Wall -Wextra -pedantic)
endif()

# osc_batch.c includes ../osc.c, so neither links brt_osc
brt_add_batch_model(runtime_osc_batch osc osc_batch.c)
target_compile_options(runtime_osc_batch PRIVATE ${_brt_warn})

brt_add_batch_model(runtime_osc_fakegpu osc_fakegpu osc_fakegpu.c)
target_compile_options(runtime_osc_fakegpu PRIVATE ${_brt_warn})

add_test(NAME runtime_batch
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/batch.sh
                 $<TARGET_FILE:runtime_osc> $<TARGET_FILE:runtime_osc_batch>
                 $<TARGET_FILE:runtime_osc_fakegpu>
                 ${CMAKE_CURRENT_BINARY_DIR}/run)
set_tests_properties(runtime_batch PROPERTIES PROCESSORS 2 TIMEOUT 120)
