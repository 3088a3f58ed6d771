# The project's own builds of the examples carry every fixed-step method:
# the tests run each of them (tests/mpi/exact.sh, tests/runtime).  A
# user's build, like generated/, carries the diagram's method alone.
set(BLOCKC_SOLVERS all)
# The example diagrams, built the way a user's project builds its own.
blockc_add_model(NAME kvasnica_longitudinal DIAGRAM kvasnica_longitudinal.xml)
blockc_add_model(NAME mass_spring_damper DIAGRAM mass_spring_damper.xml)
blockc_add_model(NAME pid_loop DIAGRAM pid_loop.xml)
blockc_add_model(NAME lift_table DIAGRAM lift_table.xml DEPENDS lift_table.csv)
blockc_add_model(NAME digital_pid DIAGRAM digital_pid.xml)
blockc_add_model(NAME dc_motor DIAGRAM dc_motor.xml)

# The diagrams that mark partitions, split over MPI ranks the same way.
blockc_add_mpi_model(NAME kvasnica_longitudinal DIAGRAM kvasnica_longitudinal.xml)
blockc_add_mpi_model(NAME pid_loop DIAGRAM pid_loop.xml)
blockc_add_mpi_model(NAME digital_pid DIAGRAM digital_pid.xml)

# NASA's 6DoF check cases (NASA/TM-2015-218675), tests/nasa compares
# their traces with the published ones.
foreach(c 01 02 03 06)
  blockc_add_model(NAME atmos_${c} DIAGRAM nasa/atmos_${c}.xml)
endforeach()

# NASA's F-16 from its DAVE-ML files (diagrams/f16/), the vehicle of
# check cases 11 and 13.1-13.3 (tests/f16).
file(GLOB _f16_dml ${CMAKE_CURRENT_SOURCE_DIR}/f16/*.dml)
blockc_add_model(NAME f16 DIAGRAM f16/f16.xml DEPENDS ${_f16_dml})
if(TARGET brt_mpi)
  blockc_add_mpi_model(NAME f16 DIAGRAM f16/f16.xml DEPENDS ${_f16_dml})
endif()
