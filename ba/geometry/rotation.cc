// Exact SO(3) exponential and logarithm with small-angle series branches (Sophus style).
#include "ba/geometry/rotation.h"

#include <cmath>

namespace boresight {
namespace {
// Below this angle the closed forms lose relative precision (1 - cos) and the series
// with three terms is exact to double precision (next term ~ 1e-4^6 / 5040).
constexpr double kSeriesAngle = 1e-4;
}  // namespace

Eigen::Matrix3d Phi(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(),  //
      v.z(), 0.0, -v.x(),   //
      -v.y(), v.x(), 0.0;
  return m;
}

Eigen::Matrix3d ExpRotation(const Eigen::Vector3d& phi) {
  const double theta2 = phi.squaredNorm();
  const double theta = std::sqrt(theta2);
  double a;  // sin(theta) / theta
  double b;  // (1 - cos(theta)) / theta^2
  if (theta < kSeriesAngle) {
    a = 1.0 - theta2 / 6.0 + theta2 * theta2 / 120.0;
    b = 0.5 - theta2 / 24.0 + theta2 * theta2 / 720.0;
  } else {
    a = std::sin(theta) / theta;
    b = (1.0 - std::cos(theta)) / theta2;
  }
  const Eigen::Matrix3d k = Phi(phi);
  return Eigen::Matrix3d::Identity() + a * k + b * k * k;
}

Eigen::Vector3d LogRotation(const Eigen::Matrix3d& rotation) {
  Eigen::Quaterniond q(rotation);
  q.normalize();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();  // the short way round: angle <= pi
  const Eigen::Vector3d v = q.vec();
  const double sin_half = v.norm();
  const double w = q.w();
  if (sin_half < kSeriesAngle) {
    // angle / sin(angle/2) = 2 / w * (1 - sin_half^2 / (3 w^2)) + O(sin_half^4).
    return (2.0 / w) * (1.0 - sin_half * sin_half / (3.0 * w * w)) * v;
  }
  const double angle = 2.0 * std::atan2(sin_half, w);
  return (angle / sin_half) * v;
}

Eigen::Matrix3d LeftJacobian(const Eigen::Vector3d& phi) {
  const double theta2 = phi.squaredNorm();
  const double theta = std::sqrt(theta2);
  double b;  // (1 - cos) / theta^2
  double c;  // (theta - sin) / theta^3
  if (theta < kSeriesAngle) {
    b = 0.5 - theta2 / 24.0 + theta2 * theta2 / 720.0;
    c = 1.0 / 6.0 - theta2 / 120.0 + theta2 * theta2 / 5040.0;
  } else {
    b = (1.0 - std::cos(theta)) / theta2;
    c = (theta - std::sin(theta)) / (theta2 * theta);
  }
  const Eigen::Matrix3d k = Phi(phi);
  return Eigen::Matrix3d::Identity() + b * k + c * k * k;
}

Eigen::Matrix3d RightJacobian(const Eigen::Vector3d& phi) { return LeftJacobian(-phi); }

Eigen::Matrix3d RightJacobianInverse(const Eigen::Vector3d& phi) {
  const double theta2 = phi.squaredNorm();
  const double theta = std::sqrt(theta2);
  double d;  // (1 - (theta/2) cot(theta/2)) / theta^2
  if (theta < kSeriesAngle) {
    d = 1.0 / 12.0 + theta2 / 720.0 + theta2 * theta2 / 30240.0;
  } else {
    // The half-angle cotangent stays finite at pi, where (1 + cos) / sin is 0 / 0.
    const double half = 0.5 * theta;
    d = (1.0 - half * std::cos(half) / std::sin(half)) / theta2;
  }
  const Eigen::Matrix3d k = Phi(phi);
  return Eigen::Matrix3d::Identity() + 0.5 * k + d * k * k;
}

Eigen::Matrix3d RightJacobianTimeDerivative(const Eigen::Vector3d& phi,
                                            const Eigen::Vector3d& phi_dot) {
  // J_r = E3 - b(s) K + c(s) K^2 with s = |phi|^2, K = Phi(phi); b and c as in
  // LeftJacobian, and db/ds, dc/ds below.
  const double s = phi.squaredNorm();
  const double theta = std::sqrt(s);
  double b, c, db_ds, dc_ds;
  // The closed forms of db/ds and dc/ds cancel to O(eps / theta^4) (dc/ds: 1e-8 relative
  // at 1e-2 rad), so below 0.1 rad the Taylor series is used, cut after s^4: the
  // remainder is below 1e-20 there.
  constexpr double kDerivativeSeriesAngle = 0.1;
  if (theta < kDerivativeSeriesAngle) {
    b = 0.5 - s / 24.0 + s * s / 720.0 - s * s * s / 40320.0;
    c = 1.0 / 6.0 - s / 120.0 + s * s / 5040.0 - s * s * s / 362880.0;
    db_ds = -1.0 / 24.0 + s / 360.0 - s * s / 13440.0 + s * s * s / 907200.0 -
            s * s * s * s / 95800320.0;
    dc_ds = -1.0 / 120.0 + s / 2520.0 - s * s / 120960.0 + s * s * s / 9979200.0 -
            s * s * s * s / 1245404160.0;
  } else {
    const double sin_half = std::sin(0.5 * theta);
    const double one_minus_cos = 2.0 * sin_half * sin_half;  // no cancellation
    const double sin_theta = std::sin(theta);
    b = one_minus_cos / s;
    c = (theta - sin_theta) / (s * theta);
    db_ds = (theta * sin_theta - 2.0 * one_minus_cos) / (2.0 * s * s);
    dc_ds = (theta * one_minus_cos - 3.0 * (theta - sin_theta)) / (2.0 * s * s * theta);
  }
  const double ds_dt = 2.0 * phi.dot(phi_dot);
  const Eigen::Matrix3d k = Phi(phi);
  const Eigen::Matrix3d k_dot = Phi(phi_dot);
  return -db_ds * ds_dt * k - b * k_dot + dc_ds * ds_dt * k * k +
         c * (k_dot * k + k * k_dot);
}

Eigen::Quaterniond QuaternionWxyz(double w, double x, double y, double z) {
  return Eigen::Quaterniond(w, x, y, z);
}

Eigen::Matrix3d CorrectedCek(const Eigen::Vector3d& theta,
                             const Eigen::Matrix3d& c_ek_model) {
  return ExpRotation(-theta) * c_ek_model;
}

double RotationDistance(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return LogRotation(a.transpose() * b).norm();
}

}  // namespace boresight
