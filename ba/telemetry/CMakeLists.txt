# ba_telemetry: interpolation of the star-tracker and ephemeris streams and where an
# epoch lies in them. Pure math on times in seconds: no files, no UTC, no model types.
boresight_add_library(ba_telemetry SOURCES position_interpolation.cc
                      attitude_interpolation.cc stream_coverage.cc)
target_link_libraries(ba_telemetry PUBLIC ba_geometry Eigen3::Eigen)
boresight_precompile_headers(ba_telemetry eigen)
