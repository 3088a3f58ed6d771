# Frames, earth and atmosphere (blockc/blocks/blocks_env.c, runtime/brt_env.h).
#
# Golden traces: each model reads its inputs from a CSV file
# (--input, held, one row per second) and its trace is compared with
# references that make_refs.py computed with NumPy and SciPy, or copied
# from NASA's check cases (nasa/README.md) and the 1976 standard's
# tables.  tracecmp passes |a - r| <= atol + rtol * max|r| per column;
# the atmosphere's outputs are compared as logarithms (env_atmos.xml),
# so an atol on them is a relative tolerance.  Each tolerance is a few times
# the largest error measured against its reference (given beside it).
set(_env ${CMAKE_CURRENT_SOURCE_DIR})
set(_golden ${CMAKE_CURRENT_SOURCE_DIR}/../golden.sh)
foreach(m env_rot env_geo env_nasa env_atmos env_air)
  blockc_add_model(NAME ${m} DIAGRAM ${_env}/${m}.xml)
endforeach()

# name model reference rtol atol [options]
function(env_test name model ref rtol atol)
  add_test(NAME ${name}
    COMMAND sh ${_golden} $<TARGET_FILE:${model}> $<TARGET_FILE:tracecmp>
            ${_env}/${ref} ${rtol} ${atol} --interp hold ${ARGN})
endfunction()

# Rotations against SciPy: DCMs, quaternions and the Euler angles of
# quaternions to rounding (1.3e-15 measured).  The Euler angles of a DCM
# lose accuracy as 1/cos(pitch) near +-90 degrees: 2.5e-10 rad at
# 89.9999 degrees (SciPy's error: blockc's against the exact input
# angles is 1.6e-11), 1.9e-12 at 89.99, 1.6e-15 below 75.
env_test(env_rotations env_rot env_rot.ref.csv 0 1e-14
         --input ${_env}/env_rot.in.csv)
env_test(env_rotations_euler env_rot env_rot_euler.ref.csv 0 3e-9
         --input ${_env}/env_rot.in.csv)

# WGS-84 and a sphere, both ways, the round trip, poles and equator:
# angles 2.2e-16 rad, lengths 4.2e-16 of the largest (1.5e-8 m at
# 3.6e7 m); J2 and point-mass gravitation 3.6e-16.
env_test(env_geodetic_angles env_geo env_geo_angles.ref.csv 0 5e-15
         --input ${_env}/env_geo.in.csv)
env_test(env_geodetic_lengths env_geo env_geo_lengths.ref.csv 5e-15 0
         --input ${_env}/env_geo.in.csv)
env_test(env_gravity env_geo env_geo_gravity.ref.csv 5e-15 0
         --input ${_env}/env_geo.in.csv)

# NASA's Atmos_01, SIM 05, in feet: latitude and longitude to 1.6e-20
# degrees (both are 0 to rounding on this trajectory); altitude 4.1e-5
# ft (1.4e-9 of 30 000 ft: SIM 05's own conversion); |g| with J2
# 5.3e-10 ft/s^2 (1.7e-11 relative); the point mass against mu/|r|^2
# 4.4e-16.
env_test(env_nasa_angles env_nasa env_nasa_angles.ref.csv 0 1e-12
         --input ${_env}/env_nasa.in.csv)
env_test(env_nasa_altitude env_nasa env_nasa_altitude.ref.csv 1e-8 0
         --input ${_env}/env_nasa.in.csv)
env_test(env_nasa_gravity env_nasa env_nasa_gravity.ref.csv 2e-10 0
         --input ${_env}/env_nasa.in.csv)
env_test(env_nasa_gravity_spherical env_nasa env_nasa_sph.ref.csv 5e-15 0
         --input ${_env}/env_nasa.in.csv)

# The atmosphere, relative errors (the columns are logarithms):
# - the standard's printed tables, -5 to 80 km: T 2.2e-6 and a 2.0e-6
#   (their rounding to 0.001), p 8.5e-6 and rho 8.8e-6 (growing with
#   altitude: the printed 6-digit values sit up to 9e-6 below the
#   standard's own equations, 7.7e-6 at 71 km where its layer table
#   gives 3.9564 Pa, as blockc does);
# - NASA SIM 05: T 7.1e-14, p 1.2e-6, rho 2.5e-6, a 1.1e-6;
# - NASA SIM 04: T 1.6e-12, p 9.7e-6, rho 4.0e-7, a 4.3e-7 (SIM 04's
#   and SIM 05's pressures differ by 1e-5 between themselves);
# - the layer equations (make_refs.py us76) from -6 to 100 km, each
#   layer's base and 1 mm either side, in SI and English units: 1.1e-14.
env_test(env_atmos_table env_atmos env_atmos_table.ref.csv 0 2e-5
         --input ${_env}/env_atmos_table.in.csv --stop 19)
env_test(env_atmos_sim05 env_atmos env_atmos_sim05.ref.csv 0 1e-5
         --input ${_env}/env_atmos_sim05.in.csv --stop 300)
env_test(env_atmos_sim04 env_atmos env_atmos_sim04.ref.csv 0 3e-5
         --input ${_env}/env_atmos_sim04.in.csv --stop 300)
env_test(env_atmos_sweep env_atmos env_atmos_sweep.ref.csv 0 1e-13
         --input ${_env}/env_atmos_sweep.in.csv --stop 233)

# AirData and MatrixMultiply against NumPy: 1.9e-16 of each column's
# largest value.
env_test(env_airdata env_air env_air.ref.csv 5e-15 0
         --input ${_env}/env_air.in.csv)

# The runtime functions at their edges: exactly on the axis and in the
# equatorial plane, the sphere, round trips near the surface, still air.
add_executable(test_env test_env.c)
target_include_directories(test_env PRIVATE ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(test_env PRIVATE m)
add_test(NAME env_runtime COMMAND test_env)

# Cross-backend: env_sweep (every block of the family, a tunable height
# scale and ellipsoid) on the CPU batch target, every instance equal to
# the single process bit for bit; with nvcc, the CUDA program (which
# must compile as C++; it checks itself against the CPU on a GPU and is
# skipped without one); and over two MPI ranks, the trace equal to the
# single process's byte for byte.
blockc_add_model(NAME env_sweep DIAGRAM ${_env}/env_sweep.xml)
if(TARGET brt_batch)
  blockc_add_batch_model(NAME env_sweep DIAGRAM ${_env}/env_sweep.xml
    EXECUTABLE env_sweep_batch_t)
  add_test(NAME batch_identical_env_sweep
    COMMAND sh ${PROJECT_SOURCE_DIR}/tests/batch/identical.sh
            $<TARGET_FILE:env_sweep> $<TARGET_FILE:env_sweep_batch_t>
            "hscale=0.5:1.5:5" "hscale=%s")
  if(CMAKE_CUDA_COMPILER)
    blockc_add_cuda_model(NAME env_sweep DIAGRAM ${_env}/env_sweep.xml
      EXECUTABLE env_sweep_cuda_t)
    add_test(NAME cuda_check_env_sweep
      COMMAND sh ${PROJECT_SOURCE_DIR}/tests/batch/cuda_check.sh
              $<TARGET_FILE:env_sweep_cuda_t> "hscale=0.5:1.5:5")
    set_tests_properties(cuda_check_env_sweep PROPERTIES SKIP_RETURN_CODE 77)
  endif()
endif()
if(TARGET brt_mpi)
  blockc_add_mpi_model(NAME env_sweep DIAGRAM ${_env}/env_sweep.xml RANKS 2
    EXECUTABLE env_sweep_auto2)
  add_test(NAME mpi_exact_env_sweep
    COMMAND sh ${PROJECT_SOURCE_DIR}/tests/mpi/exact.sh
            $<TARGET_FILE:env_sweep> $<TARGET_FILE:env_sweep_auto2> 2)
  set_tests_properties(mpi_exact_env_sweep PROPERTIES RUN_SERIAL TRUE)
endif()
