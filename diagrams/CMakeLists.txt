# The example diagrams, built the way a user's project builds its own.
blockc_add_model(NAME kvasnica_longitudinal DIAGRAM kvasnica_longitudinal.xml)
blockc_add_model(NAME mass_spring_damper DIAGRAM mass_spring_damper.xml)
blockc_add_model(NAME pid_loop DIAGRAM pid_loop.xml)

# The diagrams that mark partitions, split over MPI ranks the same way.
blockc_add_mpi_model(NAME kvasnica_longitudinal DIAGRAM kvasnica_longitudinal.xml)
blockc_add_mpi_model(NAME pid_loop DIAGRAM pid_loop.xml)
