# The 6DoF blocks against closed forms and conservation laws
# (test_sixdof.c says which); the NASA check cases are in tests/nasa.
set(_six ${CMAKE_CURRENT_SOURCE_DIR})
foreach(m torque_free const_force spin rocket)
  blockc_add_model(NAME ${m} DIAGRAM ${_six}/${m}.xml)
endforeach()
add_executable(test_sixdof test_sixdof.c)
target_link_libraries(test_sixdof PRIVATE torque_free_model const_force_model
  spin_model rocket_model PkgConfig::CHECK m)
add_test(NAME sixdof_closed_forms COMMAND test_sixdof)

# On two MPI ranks, byte for byte: SixDofBody and SixDofEcef with the
# SixDofAccel blocks that serve them; the rocket and the frozen body in its
# enabled subsystem.
if(TARGET brt_mpi)
  foreach(m const_force rocket)
    blockc_add_mpi_model(NAME ${m} DIAGRAM ${_six}/${m}.xml
      RANKS 2 EXECUTABLE ${m}_auto2)
    add_test(NAME mpi_exact_${m}
      COMMAND sh ${PROJECT_SOURCE_DIR}/tests/mpi/exact.sh
              $<TARGET_FILE:${m}> $<TARGET_FILE:${m}_auto2> 2)
    set_tests_properties(mpi_exact_${m} PROPERTIES RUN_SERIAL TRUE)
  endforeach()
endif()
