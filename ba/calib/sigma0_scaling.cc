// Every covariance a calibration result carries, scaled in one place so that no output
// shows a mix of scaled and unscaled figures.
#include "ba/calib/sigma0_scaling.h"

namespace boresight {

bool ScaleCovarianceBySigma0(CalibrationResult* result, std::string* why) {
  if (!result->sigma0) {
    *why = "no redundancy (degrees of freedom " +
           std::to_string(result->degrees_of_freedom) +
           "): sigma0 is not estimated, the covariance is left unscaled";
    return false;
  }
  bool any = false;
  for (const CameraCalibration& c : result->cameras) any = any || c.covariance_rad2;
  if (!any) {
    *why = "the solver gave no covariance to scale";
    return false;
  }
  const double s = *result->sigma0, s2 = s * s;
  for (CameraCalibration& c : result->cameras) {
    if (c.covariance_rad2) *c.covariance_rad2 *= s2;
    if (c.theta_model_covariance_rad2) *c.theta_model_covariance_rad2 *= s2;
    if (c.parameter_covariance) *c.parameter_covariance *= s2;
    if (c.sd_focal_m) *c.sd_focal_m *= s;
    if (c.interior_covariance) *c.interior_covariance *= s2;
    if (c.sd_time_offset_s) *c.sd_time_offset_s *= s;
  }
  for (std::optional<Eigen::Matrix3d>& p : result->point_covariances_m2)
    if (p) *p *= s2;
  result->covariance_scaled_by_sigma0 = s;
  return true;
}

}  // namespace boresight
