pitchx_module(vehicle DEPS pitchx_config)
