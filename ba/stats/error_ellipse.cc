// Error ellipses (see error_ellipse.h): the 2x2 covariance's eigen-decomposition.
#include "ba/stats/error_ellipse.h"

#include <Eigen/Eigenvalues>

namespace boresight {

ErrorEllipse EllipseOfCovariance(const Eigen::Matrix2d& covariance_m2) {
  ErrorEllipse e;
  e.covariance_m2 = covariance_m2;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(e.covariance_m2);
  const Eigen::Vector2d values = eig.eigenvalues().cwiseMax(0.0);  // ascending
  e.semi_major_m = std::sqrt(values[1]);
  e.semi_minor_m = std::sqrt(values[0]);
  const Eigen::Vector2d axis = eig.eigenvectors().col(1);
  double angle = std::atan2(axis.y(), axis.x());
  if (angle <= -M_PI / 2) angle += M_PI;
  if (angle > M_PI / 2) angle -= M_PI;
  e.angle_rad = angle;
  return e;
}

ErrorEllipse ErrorEllipseOf(const std::vector<Eigen::Vector2d>& errors_m) {
  ErrorEllipse e;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& x : errors_m)
    if (x.allFinite()) {
      sum += x;
      ++e.n;
    }
  if (e.n < 2) return e;
  e.mean_m = sum / e.n;
  Eigen::Matrix2d s = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector2d& x : errors_m)
    if (x.allFinite()) s += (x - e.mean_m) * (x - e.mean_m).transpose();
  const ErrorEllipse axes = EllipseOfCovariance(s / (e.n - 1));
  e.covariance_m2 = axes.covariance_m2;
  e.semi_major_m = axes.semi_major_m;
  e.semi_minor_m = axes.semi_minor_m;
  e.angle_rad = axes.angle_rad;
  return e;
}

}  // namespace boresight
