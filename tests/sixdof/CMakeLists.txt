# The 6DoF blocks against closed forms and conservation laws
# (test_sixdof.c says which); the NASA check cases are in tests/nasa.
set(_six ${CMAKE_CURRENT_SOURCE_DIR})
foreach(m torque_free const_force spin)
  blockc_add_model(NAME ${m} DIAGRAM ${_six}/${m}.xml)
endforeach()
add_executable(test_sixdof test_sixdof.c)
target_link_libraries(test_sixdof PRIVATE torque_free_model const_force_model
  spin_model PkgConfig::CHECK m)
add_test(NAME sixdof_closed_forms COMMAND test_sixdof)

# SixDofBody and the SixDofAccel that serves it on two MPI ranks and on
# the CPU batch target.
if(TARGET brt_mpi)
  blockc_add_mpi_model(NAME const_force DIAGRAM ${_six}/const_force.xml
    RANKS 2 EXECUTABLE const_force_auto2)
  add_test(NAME mpi_exact_const_force
    COMMAND sh ${PROJECT_SOURCE_DIR}/tests/mpi/exact.sh
            $<TARGET_FILE:const_force> $<TARGET_FILE:const_force_auto2> 2)
  set_tests_properties(mpi_exact_const_force PROPERTIES RUN_SERIAL TRUE)
endif()
