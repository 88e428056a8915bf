boresight_add_test(NAME test_sim
  SOURCES random_test.cc orbit_test.cc simulator_test.cc telemetry_sim_test.cc campaign_test.cc
    simulator_fingerprint_test.cc strip_test.cc
  LIBS ba_sim ba_model)
