# blockc fmt (run.sh): the project's diagrams are canonical; a messy
# diagram against its hand-written canonical text (messy.expected);
# idempotence, comments and number spellings kept, --check, invalid
# diagrams (malformed.xml) reported with no file touched.
add_test(NAME fmt
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run.sh $<TARGET_FILE:blockc>
          ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
