# models/: the registry (lookups, iteration, the refusals of model_register) and the built-in
# tables, each against the engine's own functions called directly
pitchx_test(models_registry SOURCES test_models.c LIBS pitchx_models)
# the recoil pulse in each engine against the station's angular-momentum balance about O
pitchx_test(models_recoil SOURCES test_recoil.c LIBS pitchx_models)
