pitchx_module(trace DEPS pitchx_config)
