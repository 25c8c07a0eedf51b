pitchx_test(vehicle_laws SOURCES test_laws.c LIBS pitchx_vehicle)
