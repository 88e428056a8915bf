# ba_model: the in-memory image set, the camera model, the measured exposure geometry.
boresight_add_library(ba_model SOURCES image_set.cc camera_model.cc exposure.cc
                      telemetry_exposure.cc summary.cc convention_diagnosis.cc
                      theta_model.cc orbit_phase.cc)
target_link_libraries(ba_model PUBLIC ba_geometry Eigen3::Eigen PRIVATE ba_telemetry)
boresight_precompile_headers(ba_model eigen)
