# blockc test, the golden-trace workflow (run.sh says what it checks),
# and the project's own golden traces through blockc_add_trace_test():
# each against an independent reference.
add_test(NAME golden_workflow
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run.sh $<TARGET_FILE:blockc>
          ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(golden_workflow PROPERTIES RUN_SERIAL TRUE)

# mass_spring_damper against its exact solution (make_refs.py): RK4 at
# 0.01 s is within 1e-8; on one process and on the CPU batch backend.
foreach(t c batch)
  blockc_add_trace_test(NAME golden_mass_spring_damper_${t}
    DIAGRAM ${PROJECT_SOURCE_DIR}/diagrams/mass_spring_damper.xml
    GOLDEN ${CMAKE_CURRENT_SOURCE_DIR}/mass_spring_damper.exact.csv
    ATOL 1e-8 RTOL 0 TARGET ${t} ARGS --decimate 10)
endforeach()

# digital_pid against its plant discretised exactly (tests/blocks/discrete/
# digital_pid_ref.py): within 1e-12 + 1e-10 |reference| at every point.
blockc_add_trace_test(NAME golden_digital_pid_blockc_test
  DIAGRAM ${PROJECT_SOURCE_DIR}/diagrams/digital_pid.xml
  GOLDEN ${PROJECT_SOURCE_DIR}/tests/blocks/discrete/digital_pid_ref.csv
  ATOL 1e-12 RTOL 1e-10)
