# Oracles for the analytic model: Lagrange's equations, energy balance, static settlement and
# linearized modes against independent test-local integrators and spectra.
pitchx_test(analytic_model_model SOURCES test_model.c LIBS pitchx_analytic)
pitchx_test(analytic_model_equilibrium SOURCES test_equilibrium.c LIBS pitchx_analytic)
pitchx_test(analytic_model_modes SOURCES test_modes.c
  LIBS pitchx_analytic ${LAPACKE_LIB} PkgConfig::FFTW)
pitchx_test(analytic_model_payload SOURCES test_payload.c LIBS pitchx_analytic)
