pitchx_module(pages DEPS pitchx_ride pitchx_reports pitchx_compare pitchx_models
  pitchx_terrain pitchx_config m)
