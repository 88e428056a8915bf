// --scale_covariance_by_sigma0 for the joint adjustment: the calibration's covariances
// (ba/calib/sigma0_scaling.h) and every located point's, with its ENU sd, CE90 and LE90
// recomputed from the scaled covariance. Check-point errors are measured, not scaled.
#ifndef BORESIGHT_BA_GEOREF_ADJUST_SIGMA0_SCALING_H_
#define BORESIGHT_BA_GEOREF_ADJUST_SIGMA0_SCALING_H_

#include <string>

#include "ba/georef/adjust.h"

namespace boresight {

// False with *why (nothing changed) when the adjustment has no sigma0 or no covariance.
bool ScaleAdjustCovarianceBySigma0(AdjustResult* result, std::string* why);

}  // namespace boresight

#endif  // BORESIGHT_BA_GEOREF_ADJUST_SIGMA0_SCALING_H_
