// Height above the ellipsoid through GeographicLib's exact reverse transform.
#include "residuals/height_residual.h"

#include <glog/logging.h>

#include <Eigen/Core>
#include <cmath>

#include "ba/geometry/wgs84.h"

namespace boresight {

HeightResidual::HeightResidual(double height_m, double sigma_m) : height_m_(height_m) {
  CHECK_GT(sigma_m, 0.0);
  inv_sigma_ = 1.0 / sigma_m;
}

bool HeightResidual::Evaluate(double const* const* parameters, double* residuals,
                              double** jacobians) const {
  const Eigen::Map<const Eigen::Vector3d> point(parameters[0]);
  if (!point.allFinite()) return false;
  const Geodetic geodetic = GeodeticFromEcef(point);
  residuals[0] = (geodetic.h_m - height_m_) * inv_sigma_;
  if (jacobians == nullptr || jacobians[0] == nullptr) return true;
  // The up vector is EcefFromEnu(lat, lon).col(2), written out to skip the rest.
  const double cos_lat = std::cos(geodetic.lat_rad);
  jacobians[0][0] = inv_sigma_ * cos_lat * std::cos(geodetic.lon_rad);
  jacobians[0][1] = inv_sigma_ * cos_lat * std::sin(geodetic.lon_rad);
  jacobians[0][2] = inv_sigma_ * std::sin(geodetic.lat_rad);
  return true;
}

}  // namespace boresight
