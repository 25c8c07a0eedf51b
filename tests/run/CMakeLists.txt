# run/: the reports' provenance (a short paper-knm run, then the failure and ride reports)
pitchx_test(run_provenance SOURCES test_provenance.c LIBS pitchx_run)
# run/: a model registered from the test (the analytic model as "analytic-rk4") found by the
# registry's lookup and run by the generic engine child, against the analytic model in process
pitchx_test(run_registry SOURCES test_registry.c LIBS pitchx_run)
# run/: a third model registered at run time ("analytic-rk4") run, compared (every pair) and
# reported by the run and paper pipelines with no other change; its failing pair fails the run
pitchx_test(run_three SOURCES test_three.c LIBS pitchx_sweep pitchx_speed)
# run/: the triangle in every report of run and of each paper reading: a model made wrong on
# purpose (the analytic table with a 5 % stiffer tyre) named as the one that stands apart; no
# triangle with two models
pitchx_test(run_triangle SOURCES test_triangle.c LIBS pitchx_run)
