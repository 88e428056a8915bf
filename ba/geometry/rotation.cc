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
