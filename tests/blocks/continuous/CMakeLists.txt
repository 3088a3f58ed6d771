# The blocks of blockc/blocks/blocks_continuous.c: golden traces against
# SciPy and NumPy (reference.py, which made continuous.csv, and
# pid_reference.py, pid.csv), and the other backends against the single
# process, bit for bit.
#
# rtol 2e-8 of each column's largest value, atol 0: the ZeroPole columns
# are rk4's step responses at h = 1/64 against lsim's exact ones, which
# differ by rk4's error (measured: 7.5e-9 of zp_bi's scale; the same
# model under --solver cvode --rtol 1e-13 agrees to 3e-12, so the
# difference is rk4's); the Derivative columns are
# exact quotients of exact binary fractions, equal to the bit.
set(_golden ${CMAKE_CURRENT_SOURCE_DIR}/../golden.sh)
blockc_add_model(NAME continuous DIAGRAM continuous.xml)
add_test(NAME blocks_continuous
  COMMAND sh ${_golden} $<TARGET_FILE:continuous> $<TARGET_FILE:tracecmp>
          ${CMAKE_CURRENT_SOURCE_DIR}/continuous.csv 2e-8 0)
# PID: pid_reference.py, closed forms and SciPy's solve_ivp at rtol
# 1e-12.  The trace is the model's own derivatives integrated by CVODE at
# rtol 1e-12 (the runner's --solver cvode), rtol 1e-8: measured 4.5e-10
# (pid_sat), 6e-11 elsewhere.  rk4 at h = 1/64 differs from the exact
# trace by its own error, 2e-5 on the filter's fast pole (N h = 0.31)
# and 3e-3 where the clamp switches within a step, too loose a test of
# the block; the batch and MPI tests below run rk4.
blockc_add_model(NAME pid DIAGRAM pid.xml)
add_test(NAME blocks_pid
  COMMAND sh ${_golden} $<TARGET_FILE:pid> $<TARGET_FILE:tracecmp>
          ${CMAKE_CURRENT_SOURCE_DIR}/pid.csv 1e-8 0
          --solver cvode --rtol 1e-12 --atol 1e-14)
# PID's ideal form: pid_reference.py's parallel equivalents, checked as
# blocks_pid is (CVODE at rtol 1e-12, rtol 1e-8); a diagram of its own,
# since CVODE's steps over a model depend on all its states.
blockc_add_model(NAME pid_ideal DIAGRAM pid_ideal.xml)
add_test(NAME blocks_pid_ideal
  COMMAND sh ${_golden} $<TARGET_FILE:pid_ideal> $<TARGET_FILE:tracecmp>
          ${CMAKE_CURRENT_SOURCE_DIR}/pid_ideal.csv 1e-8 0
          --solver cvode --rtol 1e-12 --atol 1e-14)
# SecondOrderIntegrator: soi_reference.py, closed forms piece by piece;
# every motion is quadratic (rk4 is exact) and every limit met on the
# grid, so the trace agrees to rounding (rtol 1e-14; measured below).
blockc_add_model(NAME soi DIAGRAM soi.xml)
add_test(NAME blocks_soi
  COMMAND sh ${_golden} $<TARGET_FILE:soi> $<TARGET_FILE:tracecmp>
          ${CMAKE_CURRENT_SOURCE_DIR}/soi.csv 1e-14 0)
# TransportDelay and VariableTransportDelay: delay_reference.py, the
# delayed sine in closed form (delays of whole steps, equal to the bit),
# the documented interpolation of the sampled inputs and the loops'
# recurrences (rk4 at h = 1/64 for td_int, as the model runs); rtol
# 1e-13 for libm's and NumPy's sines.
blockc_add_model(NAME delay DIAGRAM delay.xml)
add_test(NAME blocks_delay
  COMMAND sh ${_golden} $<TARGET_FILE:delay> $<TARGET_FILE:tracecmp>
          ${CMAKE_CURRENT_SOURCE_DIR}/delay.csv 1e-13 0)

# The batch target: a sweep of p (zp_tun's pole and gain) and of kp
# (pid_tun's P), every instance equal to the single process with that
# value (tests/batch).  With nvcc,
# the CUDA program of the same sweep checks itself against the CPU on a
# GPU (skipped without one); and over the 2 MPI ranks blockc chooses
# (block_backends, ../CMakeLists.txt).
block_backends(continuous "p=0.5:4:5" "p=%s")
# PID's back-calculation and tracking: pid_bc_reference.py, solve_ivp at
# rtol 1e-12, the trace under CVODE at rtol 1e-12, rtol 1e-8 (measured
# 1.2e-10, pid_bc).
blockc_add_model(NAME pid_bc DIAGRAM pid_bc.xml)
add_test(NAME blocks_pid_bc
  COMMAND sh ${_golden} $<TARGET_FILE:pid_bc> $<TARGET_FILE:tracecmp>
          ${CMAKE_CURRENT_SOURCE_DIR}/pid_bc.csv 1e-8 0
          --solver cvode --rtol 1e-12 --atol 1e-14)
block_backends(pid_bc "kb=0:4:5" "kb=%s")
block_backends(pid "kp=0:4:5" "kp=%s")
block_backends(pid_ideal "kp=0:4:5" "kp=%s")
block_backends(soi "g=-2:0.5:5" "g=%s")
block_backends(delay "a=0.5:2:4" "a=%s")
# A TransportDelay in an enabled subsystem that resets it: built (its
# init writes the held output), and the other backends bit for bit.
blockc_add_model(NAME delay_enabled DIAGRAM delay_enabled.xml)
block_backends(delay_enabled "c=-1:1:3" "c=%s")
