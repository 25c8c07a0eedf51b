pitchx_module(models DEPS pitchx_analytic pitchx_mbd pitchx_mujoco pitchx_terrain pitchx_trace pitchx_config
  DEFINES PITCHX_ODE_VERSION="${ODE_VERSION}")
