# run/: the reports' provenance (a short paper-knm run, then the failure and ride reports)
pitchx_test(run_provenance SOURCES test_provenance.c LIBS pitchx_run)
# run/: a model registered from the test (the analytic model as "analytic-rk4") found by the
# registry's lookup and run by the generic engine child, against the analytic model in process
pitchx_test(run_registry SOURCES test_registry.c LIBS pitchx_run)
