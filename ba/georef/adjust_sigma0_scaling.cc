// The points' accuracy figures are recomputed rather than multiplied, so that they stay
// the same function of the covariance as everywhere else (ba/stats/accuracy.h).
#include "ba/georef/adjust_sigma0_scaling.h"

#include "ba/calib/sigma0_scaling.h"
#include "ba/stats/accuracy.h"

namespace boresight {

bool ScaleAdjustCovarianceBySigma0(AdjustResult* result, std::string* why) {
  if (!ScaleCovarianceBySigma0(&result->calibration, why)) return false;
  const double s2 = *result->calibration.covariance_scaled_by_sigma0 *
                    *result->calibration.covariance_scaled_by_sigma0;
  for (LocatedPoint& p : result->points) {
    if (!p.covariance_m2) continue;
    *p.covariance_m2 *= s2;
    p.accuracy = AccuracyFromEcefCovariance(*p.covariance_m2, p.geodetic.lat_rad,
                                            p.geodetic.lon_rad);
  }
  return true;
}

}  // namespace boresight
