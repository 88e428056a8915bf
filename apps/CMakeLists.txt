# The `boresight` executable, built at build/boresight and installed into bin/. Each
# apps/cmd_<name>.cc is one subcommand that registers itself (see command.h); the
# *_flags.cc files define the flags several commands share and parse them (and rows
# files) into ba/'s option structs.
file(GLOB BORESIGHT_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cc)
# The flag-range table and the finite checks of results: a library of their own (not
# installed) so that tests/apps checks them against the binary and docs/flags.md.
add_library(boresight_app_checks STATIC flag_ranges.cc finite_results.cc)
target_include_directories(boresight_app_checks PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(boresight_app_checks PUBLIC ba_calib ba_georef ba_model boresight_io)
add_executable(boresight main.cc log_filter.cc common_flags.cc scenario_flags.cc calibration_flags.cc robust_flags.cc
  interior_flags.cc convergence_flags.cc covariance_flags.cc telemetry_flags.cc terrain_flags.cc campaign_flags.cc
  row_flags.cc ${BORESIGHT_COMMANDS})
# "apps/command.h" and "boresight/version.h" (the libraries bring the rest).
target_include_directories(boresight PRIVATE ${PROJECT_SOURCE_DIR}
                           ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(boresight PRIVATE boresight_app_checks ba_model gflags glog::glog boresight_io residuals
                      ba_sim ba_calib ba_georef ba_experiment ba_stats)
# The flags of the outputs for the next tools (objects.gpkg, rpc/): georef, adjust, rpc.
target_sources(boresight PRIVATE geodata_flags.cc theta_model_flags.cc)
set_target_properties(boresight PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS boresight RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
boresight_precompile_headers(boresight_app_checks ceres)
boresight_precompile_headers(boresight ceres)
