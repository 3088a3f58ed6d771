# The test suite, run by ctest.  Each test names its independent
# reference: exact solutions, CVODE at tight tolerance, checked-in golden
# files, expected diagnostics.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CHECK REQUIRED IMPORTED_TARGET check)

add_subdirectory(expr)
add_subdirectory(runtime)
add_subdirectory(diagnostics)
add_subdirectory(unit)

add_executable(tracecmp tools/tracecmp.c)
target_link_libraries(tracecmp PRIVATE m)

# generated/ is a golden set: regenerated and compared byte for byte.
add_test(NAME generated
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden/check_generated.sh
          $<TARGET_FILE:blockc> ${PROJECT_SOURCE_DIR})

# Models used only by tests.
blockc_add_model(NAME logistic DIAGRAM traces/logistic.xml)
blockc_add_model(NAME forced_oscillator DIAGRAM traces/forced_oscillator.xml)
blockc_add_model(NAME lane_oscillators DIAGRAM traces/lane_oscillators.xml)

add_executable(test_convergence unit/test_convergence.c)
target_link_libraries(test_convergence PRIVATE logistic_model
  forced_oscillator_model lane_oscillators_model PkgConfig::CHECK m)
add_test(NAME convergence COMMAND test_convergence)

# Golden traces: every example's fixed-step trace against CVODE at
# rtol 1e-12 (the tolerance per example is in traces/rk4_vs_cvode.sh).
blockc_add_model(NAME block_zoo DIAGRAM traces/block_zoo.xml)
blockc_add_model(NAME limited_integrators DIAGRAM traces/limited_integrators.xml)
foreach(model kvasnica_longitudinal mass_spring_damper pid_loop block_zoo
        lane_oscillators limited_integrators)
  add_test(NAME trace_${model}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/traces/rk4_vs_cvode.sh
            $<TARGET_FILE:${model}> $<TARGET_FILE:tracecmp> ${model})
endforeach()

# Root Inports fed from a CSV file at run time.
blockc_add_model(NAME inport_integral DIAGRAM traces/inport_integral.xml)
add_test(NAME inport COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/traces/inport.sh
         $<TARGET_FILE:inport_integral>)
