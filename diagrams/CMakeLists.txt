# The example diagrams, built the way a user's project builds its own.
blockc_add_model(NAME kvasnica_longitudinal DIAGRAM kvasnica_longitudinal.xml)
blockc_add_model(NAME mass_spring_damper DIAGRAM mass_spring_damper.xml)
blockc_add_model(NAME pid_loop DIAGRAM pid_loop.xml)
blockc_add_model(NAME lift_table DIAGRAM lift_table.xml DEPENDS lift_table.csv)
blockc_add_model(NAME digital_pid DIAGRAM digital_pid.xml)

# The diagrams that mark partitions, split over MPI ranks the same way.
blockc_add_mpi_model(NAME kvasnica_longitudinal DIAGRAM kvasnica_longitudinal.xml)
blockc_add_mpi_model(NAME pid_loop DIAGRAM pid_loop.xml)
blockc_add_mpi_model(NAME digital_pid DIAGRAM digital_pid.xml)
