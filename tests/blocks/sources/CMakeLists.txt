# The blocks of blockc/blocks/blocks_sources.c: golden traces against
# NumPy and SciPy (reference.py, which made the CSVs beside it), and the
# other backends against the single process, bit for bit.
#
# sources_time: rtol 1e-12 of each column's largest value, atol 0.  The
# reference computes the chirp with SciPy (a cosine 90 degrees late) and
# the repeating sequences with np.interp (another rounding of the same
# line), so those agree to a few ulps of the phase, not to the bit
# (measured: 5.4e-15 for ch_fast at t = 4, 2.2e-16 for rs_dec); the
# square and sawtooth waves in Hz and the integral agree exactly.
# sources_discrete: the counts and clocks are exact; the draws use
# NumPy's log, sqrt and cos against the C library's (measured: 8.9e-16,
# a few ulps), hence rtol 1e-13.
set(_golden ${CMAKE_CURRENT_SOURCE_DIR}/../golden.sh)
foreach(case "sources_time;1e-12" "sources_discrete;1e-13")
  list(GET case 0 m)
  list(GET case 1 rtol)
  blockc_add_model(NAME ${m} DIAGRAM ${m}.xml)
  add_test(NAME blocks_${m}
    COMMAND sh ${_golden} $<TARGET_FILE:${m}> $<TARGET_FILE:tracecmp>
            ${CMAKE_CURRENT_SOURCE_DIR}/${m}.csv ${rtol} 0)
endforeach()

# The batch target: a sweep of each diagram's tunable parameter, every
# instance equal to the single process with that value (tests/batch);
# each diagram integrates a signal because the batch target does not
# take a model without states.  With nvcc, the CUDA program of the same
# sweep checks itself against the CPU on a GPU (skipped without one); and over the 2 MPI ranks blockc chooses
# (block_backends, ../CMakeLists.txt).
block_backends(sources_time "k=0.5:1:3" "k=%s")
block_backends(sources_discrete "m=-1:1:5" "m=%s")
