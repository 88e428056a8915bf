# boresight_bench: Google Benchmark timings of the residuals, the calibration solvers,
# single-image geo-referencing, the Monte-Carlo series and the adjustment's Schur step
# against a blocked matrix product (docs/performance.md). Built
# with the project, never run by the tests: timings are compared as ratios of one run.
add_executable(boresight_bench
  bench_main.cc
  residual_bench.cc
  calibrate_bench.cc
  georef_bench.cc
  series_bench.cc
  schur_limit_bench.cc)
target_link_libraries(boresight_bench PRIVATE
  ba_experiment ba_georef residuals ba_sim ba_calib ba_stats ba_model ba_geometry
  Ceres::ceres benchmark::benchmark glog::glog gflags)
# It reuses the autodiff twin of tests/residuals ("tests/residuals/collinearity_twin.h").
target_include_directories(boresight_bench PRIVATE ${PROJECT_SOURCE_DIR})
set_target_properties(boresight_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
boresight_precompile_headers(boresight_bench ceres)
