// Prior residuals: linear in their block, so Evaluate is a copy of a constant matrix.
#include "residuals/prior_residuals.h"

#include <glog/logging.h>

#include "ba/geometry/wgs84.h"

namespace boresight {

PointPriorResidual::PointPriorResidual(const Eigen::Vector3d& point0_m,
                                       const Eigen::Matrix3d& ecef_from_enu,
                                       const Eigen::Vector3d& sigma_enu_m)
    : point0_m_(point0_m) {
  CHECK_GT(sigma_enu_m.minCoeff(), 0.0);
  sqrt_information_ = sigma_enu_m.cwiseInverse().asDiagonal() * ecef_from_enu.transpose();
}

PointPriorResidual::PointPriorResidual(const Eigen::Vector3d& point0_m, double lat_rad,
                                       double lon_rad, const Eigen::Vector3d& sigma_enu_m)
    : PointPriorResidual(point0_m, EcefFromEnu(lat_rad, lon_rad), sigma_enu_m) {}

bool PointPriorResidual::Evaluate(double const* const* parameters, double* residuals,
                                  double** jacobians) const {
  const Eigen::Map<const Eigen::Vector3d> point(parameters[0]);
  Eigen::Map<Eigen::Vector3d>{residuals} = sqrt_information_ * (point - point0_m_);
  if (jacobians == nullptr || jacobians[0] == nullptr) return true;
  Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>{jacobians[0]} =
      sqrt_information_;
  return true;
}

AttitudePriorResidual::AttitudePriorResidual(const Eigen::Vector3d& sigma_rad) {
  CHECK_GT(sigma_rad.minCoeff(), 0.0);
  inv_sigma_ = sigma_rad.cwiseInverse();
}

bool AttitudePriorResidual::Evaluate(double const* const* parameters, double* residuals,
                                     double** jacobians) const {
  const Eigen::Map<const Eigen::Vector3d> delta(parameters[0]);
  Eigen::Map<Eigen::Vector3d>{residuals} = inv_sigma_.cwiseProduct(delta);
  if (jacobians == nullptr || jacobians[0] == nullptr) return true;
  Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>{jacobians[0]} =
      inv_sigma_.asDiagonal();
  return true;
}

PositionPriorResidual::PositionPriorResidual(double sigma_m) {
  CHECK_GT(sigma_m, 0.0);
  inv_sigma_ = 1.0 / sigma_m;
}

bool PositionPriorResidual::Evaluate(double const* const* parameters, double* residuals,
                                     double** jacobians) const {
  const Eigen::Map<const Eigen::Vector3d> position_correction(parameters[0]);
  Eigen::Map<Eigen::Vector3d>{residuals} = inv_sigma_ * position_correction;
  if (jacobians == nullptr || jacobians[0] == nullptr) return true;
  Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>{jacobians[0]} =
      inv_sigma_ * Eigen::Matrix3d::Identity();
  return true;
}

ScalarPriorResidual::ScalarPriorResidual(double sigma) {
  CHECK_GT(sigma, 0.0);
  inv_sigma_ = 1.0 / sigma;
}

bool ScalarPriorResidual::Evaluate(double const* const* parameters, double* residuals,
                                   double** jacobians) const {
  residuals[0] = inv_sigma_ * parameters[0][0];
  if (jacobians == nullptr || jacobians[0] == nullptr) return true;
  jacobians[0][0] = inv_sigma_;
  return true;
}

InteriorPriorResidual::InteriorPriorResidual(const Eigen::Matrix<double, 7, 1>& mean,
                                             const Eigen::Matrix<double, 7, 1>& sigma)
    : mean_(mean) {
  CHECK_GT(sigma.maxCoeff(), 0.0);
  for (int j = 0; j < 7; ++j) {
    CHECK_GE(sigma[j], 0.0);
    inv_sigma_[j] = sigma[j] > 0.0 ? 1.0 / sigma[j] : 0.0;
  }
}

bool InteriorPriorResidual::Evaluate(double const* const* parameters, double* residuals,
                                     double** jacobians) const {
  for (int j = 0; j < 7; ++j) residuals[j] = inv_sigma_[j] * (parameters[0][j] - mean_[j]);
  if (jacobians == nullptr || jacobians[0] == nullptr) return true;
  Eigen::Map<Eigen::Matrix<double, 7, 7, Eigen::RowMajor>> j(jacobians[0]);
  j = inv_sigma_.asDiagonal();
  return true;
}

}  // namespace boresight
