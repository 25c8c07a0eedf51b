pitchx_module(run DEPS pitchx_pages pitchx_ride pitchx_reports pitchx_compare pitchx_models pitchx_mbd
  pitchx_analytic pitchx_terrain pitchx_config m)
