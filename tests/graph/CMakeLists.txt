# blockc graph (run.sh): subsystem.xml and loop.xml against their expected
# DOT text (subsystem.dot, loop.dot), byte for byte; -o, errors, the
# command line; and, where Graphviz is installed, dot -Tsvg on the graph
# of every diagram of diagrams/.
add_test(NAME graph
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run.sh $<TARGET_FILE:blockc>
          ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
# A user's install step (scripts/deps.sh, README's quick start) installs
# Graphviz, which `blockc graph | dot` needs (deps.sh says which).
add_test(NAME graph_deps
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/deps.sh ${PROJECT_SOURCE_DIR})
