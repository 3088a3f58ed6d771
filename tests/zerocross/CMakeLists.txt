# Zero-crossing location in the reference mode (--solver cvode): models
# whose switches fall between the grid's points, against exact
# piecewise solutions (the *_ref.py scripts beside them).
set(_golden ${PROJECT_SOURCE_DIR}/tests/blocks/golden.sh)
# The relay loop: the trace against the exact solution, atol 1e-9; and
# the switching times, recovered from the trace rows that follow each
# switch, against the closed form (crossings.sh).
blockc_add_model(NAME relay_loop DIAGRAM relay_loop.xml)
add_test(NAME zerocross_relay
  COMMAND sh ${_golden} $<TARGET_FILE:relay_loop> $<TARGET_FILE:tracecmp>
          ${CMAKE_CURRENT_SOURCE_DIR}/relay_loop.csv 0 1e-9
          --solver cvode --rtol 1e-12 --atol 1e-14)
add_test(NAME zerocross_relay_times
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/relay_times.sh
          $<TARGET_FILE:relay_loop>)
# The bouncing ball: the trace against the exact parabolas, atol 1e-9
# of its 10 m; the impact times, recovered from the rows after each
# impact, against the closed form to 1e-9 s (ball_times.sh).  rtol
# 1e-14: the velocity Integrator's memory (its last reset input) changes
# at every major time, and the runner restarts CVODE whenever memory
# changes, at order 1; at rtol 1e-12 the 1000 restarts cost the trace
# 1.8e-8 m (the impact times stay within 5e-11 s either way).
blockc_add_model(NAME ball DIAGRAM ball.xml)
add_test(NAME zerocross_ball
  COMMAND sh ${_golden} $<TARGET_FILE:ball> $<TARGET_FILE:tracecmp>
          ${CMAKE_CURRENT_SOURCE_DIR}/ball.csv 0 1e-9
          --solver cvode --rtol 1e-14 --atol 1e-16)
add_test(NAME zerocross_ball_times
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/ball_times.sh $<TARGET_FILE:ball>)
