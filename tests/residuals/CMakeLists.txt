boresight_add_test(NAME test_residuals
  SOURCES residual_test_util.cc collinearity_test.cc collinearity_interior_test.cc
          lens_distortion_test.cc direction_test.cc prior_residuals_test.cc height_test.cc
  LIBS residuals ba_geometry Ceres::ceres)
target_sources(test_residuals PRIVATE gaussian_prior_residual_test.cc clocked_collinearity_test.cc
               joint_attitude_prior_test.cc theta_model_residual_test.cc)
