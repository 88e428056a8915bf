boresight_add_test(NAME test_geometry
  SOURCES rotation_test.cc utc_time_test.cc earth_orientation_test.cc wgs84_test.cc
          argument_of_latitude_test.cc
  LIBS ba_geometry PkgConfig::ERFA)
