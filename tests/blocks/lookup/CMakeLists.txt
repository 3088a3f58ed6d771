# Lookup tables (blockc/blocks/blocks_lookup.c, runtime/brt_lookup.h).
#
# Golden traces: each model's outputs against SciPy (make_refs.py wrote
# the diagrams lut1d, lut2d, lutnd, the table files in data/ and their
# *.ref.csv; /usr/bin/python3 make_refs.py rewrites them; lut1dx.py
# wrote lut1dx, Lookup1D's pchip, makima, spline ends and the cubic,
# constant and nan extrapolations).  The inputs
# are the model's own bit for bit, so flat and nearest match exactly and
# the interpolants to rounding: rtol 1e-12 of each column's largest value.
set(_lut ${CMAKE_CURRENT_SOURCE_DIR})
set(_golden ${CMAKE_CURRENT_SOURCE_DIR}/../golden.sh)
foreach(m lut1d lut2d lutnd lutcsv lut1dx)
  blockc_add_model(NAME ${m} DIAGRAM ${_lut}/${m}.xml
    DEPENDS ${_lut}/data/curve.csv ${_lut}/data/surface.csv ${_lut}/data/grid.csv)
  add_test(NAME lookup_${m}
    COMMAND sh ${_golden} $<TARGET_FILE:${m}> $<TARGET_FILE:tracecmp>
            ${_lut}/${m}.ref.csv 1e-12 0)
endforeach()

# The example diagrams/lift_table.xml (built in diagrams/): the seed's
# lift coefficient, 54 x 7, bicubic.
add_test(NAME lookup_lift_table
  COMMAND sh ${_golden} $<TARGET_FILE:lift_table> $<TARGET_FILE:tracecmp>
          ${_lut}/lift_table.ref.csv 1e-12 0)

# The runtime functions themselves: the search's answer does not depend
# on the guess (so neither does any lookup, bit for bit), edges and ties.
add_executable(test_lookup test_lookup.c)
target_include_directories(test_lookup PRIVATE ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(test_lookup PRIVATE m)
add_test(NAME lookup_runtime COMMAND test_lookup)

# Cross-backend: lut_sweep (1-D and 2-D splines, 3-D linear, a vector
# table, an Integrator, a tunable input gain) on the CPU batch target,
# every instance equal to the single process bit for bit; and over two
# MPI ranks, the trace equal to the single process's byte for byte.
blockc_add_model(NAME lut_sweep DIAGRAM ${_lut}/lut_sweep.xml)
if(TARGET brt_batch)
  blockc_add_batch_model(NAME lut_sweep DIAGRAM ${_lut}/lut_sweep.xml
    EXECUTABLE lut_sweep_batch_t)
  add_test(NAME batch_identical_lut_sweep
    COMMAND sh ${PROJECT_SOURCE_DIR}/tests/batch/identical.sh
            $<TARGET_FILE:lut_sweep> $<TARGET_FILE:lut_sweep_batch_t>
            "gain=0.5:1.5:5" "gain=%s")
endif()
if(TARGET brt_mpi)
  blockc_add_mpi_model(NAME lut_sweep DIAGRAM ${_lut}/lut_sweep.xml RANKS 2
    EXECUTABLE lut_sweep_auto2)
  add_test(NAME mpi_exact_lut_sweep
    COMMAND sh ${PROJECT_SOURCE_DIR}/tests/mpi/exact.sh
            $<TARGET_FILE:lut_sweep> $<TARGET_FILE:lut_sweep_auto2> 2)
  set_tests_properties(mpi_exact_lut_sweep PROPERTIES RUN_SERIAL TRUE)
endif()

# Prelookup, InterpolationUsingPrelookup, DirectLookupTable and
# LookupDynamic (lutmore.xml): the golden trace against NumPy/SciPy
# (lutmore.py wrote lutmore.ref.csv), rtol 1e-12 of each column's
# largest value; the columns dd1 ... dd4, the pair minus LookupND's
# linear result, are 0 in the reference, so their tolerance is 0: the
# pair is LookupND bit for bit.  Then the batch sweep of the input gain
# g, the CUDA check and the 2 MPI ranks (block_backends,
# ../CMakeLists.txt).
blockc_add_model(NAME lutmore DIAGRAM ${_lut}/lutmore.xml)
add_test(NAME lookup_lutmore
  COMMAND sh ${_golden} $<TARGET_FILE:lutmore> $<TARGET_FILE:tracecmp>
          ${_lut}/lutmore.ref.csv 1e-12 0)
block_backends(lutmore "g=0.5:1.5:5" "g=%s")
