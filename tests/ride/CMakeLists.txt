foreach(t weighting metrics)
  pitchx_test(ride_${t} SOURCES test_${t}.c LIBS pitchx_ride)
endforeach()
# the analytic model's az column (analytic_row) against the hull kinematics by hand
pitchx_test(ride_point SOURCES test_point.c LIBS pitchx_analytic)
# the two models' point acceleration and a run's ride metrics (links the whole pipeline)
pitchx_test(ride_runs SOURCES test_runs.c LIBS pitchx_run)
