pitchx_module(speed DEPS pitchx_run pitchx_pages pitchx_config m)
