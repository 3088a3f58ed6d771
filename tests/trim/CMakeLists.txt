# blockc trim and blockc linearize (run.sh says what each part checks and
# where its expected values come from).
foreach(part lti msd pendulum spin sqrt shapes table errors)
  add_test(NAME trim_${part}
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run.sh ${part}
            $<TARGET_FILE:blockc> ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/scratch)
endforeach()
