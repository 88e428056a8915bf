# ba_geometry: rotations, UTC time, Earth orientation (ERFA), WGS 84 (GeographicLib).
boresight_add_library(ba_geometry SOURCES rotation.cc utc_time.cc earth_orientation.cc wgs84.cc
                       lens_distortion.cc argument_of_latitude.cc)
target_link_libraries(ba_geometry PUBLIC Eigen3::Eigen PRIVATE PkgConfig::ERFA
                      PkgConfig::GEOGRAPHICLIB)
boresight_precompile_headers(ba_geometry eigen)
