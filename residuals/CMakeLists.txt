# residuals: Ceres cost functions with analytic Jacobians (collinearity with interior
# orientation, its distortion from ba/geometry/lens_distortion.h; direction, priors,
# geodetic height). No I/O and no image-set types: constants come in as plain numbers
# (residuals/observation.h).
# Autodiff twins live in tests/residuals only.
boresight_add_library(residuals SOURCES
  collinearity_residual.cc
  clocked_collinearity_residual.cc
  joint_attitude_prior_residual.cc
  direction_residual.cc
  prior_residuals.cc
  height_residual.cc
  theta_model_residual.cc)
target_link_libraries(residuals PUBLIC ba_geometry Ceres::ceres Eigen3::Eigen
                      PRIVATE glog::glog)
# Gaussian prior on a 3-vector (calibrated theta with its covariance, for georef).
target_sources(residuals PRIVATE gaussian_prior_residual.cc)
boresight_precompile_headers(residuals ceres)
