pitchx_module(analytic DEPS pitchx_config pitchx_terrain pitchx_vehicle pitchx_trace
  SUNDIALS::cvode SUNDIALS::arkode SUNDIALS::kinsol SUNDIALS::nvecserial
  SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense ${LAPACKE_LIB} m)
