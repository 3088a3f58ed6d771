# The diagnostics tests: one small diagram per rule that blockc enforces,
# NAME.xml, with the exact messages and exit status it must give in
# NAME.expected.  run.sh also checks that nothing is written after an
# error, and a few command-line mistakes.
add_test(NAME diagnostics
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh $<TARGET_FILE:blockc> ${CMAKE_CURRENT_SOURCE_DIR})
