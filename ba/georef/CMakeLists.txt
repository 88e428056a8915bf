# ba_georef: lines of sight (eq. 2), single-image surface intersection (closed form, the
# paper's eqs. 4-5 with the fuzzy observer, Ceres with a height residual), terrain grids,
# per-point geo-referencing and the joint adjustment of everything (specs on the
# estimation core), the calibrate-then-georef comparison of the adjust report, and the
# outputs for the next tools: RPC00B fits of each image's camera, ground shapes (95 %
# ellipses, check vectors, footprints).
boresight_add_library(ba_georef SOURCES line_of_sight.cc theta_model_input.cc terrain.cc locate.cc georef.cc
            adjust_spec.cc adjust.cc two_step.cc rpc_fit.cc image_rpc.cc ground_shapes.cc)
target_link_libraries(ba_georef PUBLIC ba_estimation ba_model ba_calib ba_stats residuals
                      Ceres::ceres)
# --scale_covariance_by_sigma0 of adjust (the calibration part is ba_calib's).
target_sources(ba_georef PRIVATE adjust_sigma0_scaling.cc)
boresight_precompile_headers(ba_georef ceres)
