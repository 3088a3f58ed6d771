# The diagnostics tests: one small diagram per rule that blockc enforces,
# NAME.xml, with the exact messages and exit status it must give in
# NAME.expected.  run.sh also checks that nothing is written after an
# error, and a few command-line mistakes.
add_test(NAME diagnostics
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh $<TARGET_FILE:blockc> ${CMAKE_CURRENT_SOURCE_DIR})
# The input limits on generated files too big to check in (limits.sh):
# 100 000 nested subsystems, a 1.2 MB attribute, 10^6 + 1 elements, and
# a chain of 10^5 blocks that must compile within seconds.
add_test(NAME diagnostics_limits
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/limits.sh $<TARGET_FILE:blockc>)
# Table files under misuse (tables.sh): a byte-order mark skipped, NUL
# bytes, a FIFO, /dev/zero and /dev/urandom, over 64 MiB, over 10^6 rows.
add_test(NAME diagnostics_tables
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tables.sh $<TARGET_FILE:blockc>)
