pitchx_module(mujoco DEPS pitchx_config pitchx_terrain pitchx_vehicle pitchx_trace mujoco::mujoco m)
