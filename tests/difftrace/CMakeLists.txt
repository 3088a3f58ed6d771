# blockc diff-trace (tests/difftrace/run.sh): small hand-written and
# generated traces whose verdict is known by construction, the exact
# first-divergence and error lines, the plot; and apart, traces of 10^6
# rows compared in a few seconds.
add_test(NAME difftrace
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run.sh $<TARGET_FILE:blockc>
          ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME difftrace_large
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run.sh $<TARGET_FILE:blockc>
          ${CMAKE_CURRENT_SOURCE_DIR} --large)
