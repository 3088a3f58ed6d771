# The C names blockc gives blocks, ports and parameters (blockc/front/names.c):
# diagrams named with reserved words and macros, overlong names, and names
# that are another's generated identifiers must compile cleanly for every
# CPU target and compute what the diagram says (run.sh, gen.sh).
add_test(NAME names
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh $<TARGET_FILE:blockc>
                 ${CMAKE_CURRENT_SOURCE_DIR})
