# The blocks of blockc/blocks/blocks_vector.c: a golden trace against
# NumPy (reference.py, which made vector.csv), and the other backends
# against the single process, bit for bit.
#
# rtol 1e-10 of each column's largest value, atol 0: the products and
# moduli agree to a few ulps (the reference rounds the Hamilton product
# in another order; measured: exact, and 2.4e-16 for QuatInverse, whose
# |q|^2 the reference squares from the rounded norm), the integral of
# |q| to rk4's error (measured: 5.4e-12).
set(_golden ${CMAKE_CURRENT_SOURCE_DIR}/../golden.sh)
blockc_add_model(NAME vector DIAGRAM vector.xml)
add_test(NAME blocks_vector
  COMMAND sh ${_golden} $<TARGET_FILE:vector> $<TARGET_FILE:tracecmp>
          ${CMAKE_CURRENT_SOURCE_DIR}/vector.csv 1e-10 0)

# The batch target: a sweep of k (an element of b, q and r), every
# instance equal to the single process with that value (tests/batch);
# int_mod gives the model the state the batch target needs.  With nvcc, the CUDA program of the same sweep checks itself
# against the CPU on a GPU (skipped without one); and over the 2 MPI ranks blockc chooses
# (block_backends, ../CMakeLists.txt).
block_backends(vector "k=-1:1:5" "k=%s")
