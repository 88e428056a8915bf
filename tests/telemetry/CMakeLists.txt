boresight_add_test(NAME test_telemetry
  SOURCES position_interpolation_test.cc attitude_interpolation_test.cc
          stream_coverage_test.cc
  LIBS ba_telemetry ba_sim ba_geometry)
