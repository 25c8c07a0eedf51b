# run/: the reports' provenance (a short paper-knm run, then the failure and ride reports)
pitchx_test(run_provenance SOURCES test_provenance.c LIBS pitchx_run)
