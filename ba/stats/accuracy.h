// Accuracy figures of a located point from its covariance: sds in the local east/north/
// up frame, CE90 (radius of the horizontal circle holding 90 % of a bivariate normal,
// computed exactly, not by the 2.146 sigma rule) and LE90 (1.6449 sigma_up).
#ifndef BORESIGHT_BA_STATS_ACCURACY_H_
#define BORESIGHT_BA_STATS_ACCURACY_H_

#include <Eigen/Core>

namespace boresight {

// Radius r with P(|x| <= r) = p for x ~ N(0, diag(var1, var2)); var >= 0, p in (0, 1).
double CircularErrorRadius(double var1, double var2, double p);

struct PointAccuracy {
  Eigen::Vector3d sd_enu_m = Eigen::Vector3d::Zero();
  double ce90_m = 0.0;
  double le90_m = 0.0;
};

// From an ECEF covariance (m^2) at geodetic (lat, lon) in rad.
PointAccuracy AccuracyFromEcefCovariance(const Eigen::Matrix3d& cov_ecef_m2, double lat_rad,
                                         double lon_rad);

}  // namespace boresight

#endif  // BORESIGHT_BA_STATS_ACCURACY_H_
