// The bundle-adjustment practice (ISIS jigsaw, most photogrammetric adjustments) of
// reporting the covariance multiplied by sigma0^2: the stated sigmas are taken as right
// in their ratios but not in their common scale, which the residuals estimate. Off by
// default: it is wrong when the sigmas are trusted, when the redundancy is small (sigma0
// itself is then uncertain by 1/sqrt(2 dof)), and for NEES / chi-square checks of the
// covariance, which assume it unscaled.
#ifndef BORESIGHT_BA_CALIB_SIGMA0_SCALING_H_
#define BORESIGHT_BA_CALIB_SIGMA0_SCALING_H_

#include <string>

#include "ba/calib/calibration_result.h"

namespace boresight {

// Multiplies every covariance of `result` (theta, the theta model, focal, interior,
// clock, markers) by sigma0^2 and records sigma0 in
// result->covariance_scaled_by_sigma0. False
// with *why (nothing changed) when the result has no sigma0 (no redundancy) or no
// covariance to scale.
bool ScaleCovarianceBySigma0(CalibrationResult* result, std::string* why);

}  // namespace boresight

#endif  // BORESIGHT_BA_CALIB_SIGMA0_SCALING_H_
