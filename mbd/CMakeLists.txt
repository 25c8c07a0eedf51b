pitchx_module(mbd DEPS pitchx_config pitchx_terrain pitchx_vehicle pitchx_trace PkgConfig::ODE m)
