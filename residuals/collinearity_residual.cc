// Analytic Jacobians of the collinearity residual by the chain rule through the chain
// w (J) -> a (E*) -> b (E) -> c = Exp(theta) b -> d (K) -> whitened pixel, using
// d(Exp(x) y)/dx = -Phi(Exp(x) y) J_l(x), J_l(-x) = J_l(x)^T, Exp(-x) = Exp(x)^T.
#include "residuals/collinearity_residual.h"

#include <glog/logging.h>

#include <cmath>

#include "ba/geometry/rotation.h"

namespace boresight {
namespace {
using Matrix23 = Eigen::Matrix<double, 2, 3>;
using RowMajor23 = Eigen::Matrix<double, 2, 3, Eigen::RowMajor>;
}  // namespace

bool IsInFront(const Eigen::Vector3d& d_k) {
  // Written so that NaN coordinates also count as "not in front".
  return d_k.z() < -kInFrontCosine * d_k.norm();
}

Eigen::Vector3d PointInCamera(const PinholeCamera& camera, const MeasuredPose& pose,
                              const Eigen::Vector3d& theta_rad,
                              const Eigen::Vector3d& delta_rad,
                              const Eigen::Vector3d& position_correction_m,
                              const Eigen::Vector3d& point_m) {
  const Eigen::Vector3d w_j = point_m - pose.position_m - position_correction_m;
  return camera.c_ek_model.transpose() *
         (ExpRotation(theta_rad) *
          (ExpRotation(delta_rad).transpose() * (pose.c_je_measured.transpose() * w_j)));
}

bool ProjectPoint(const PinholeCamera& camera, const MeasuredPose& pose,
                  const Eigen::Vector3d& theta_rad, double focal_rel,
                  const Eigen::Vector3d& delta_rad,
                  const Eigen::Vector3d& position_correction_m,
                  const Eigen::Vector3d& point_m, Eigen::Vector2d* pixel) {
  const Eigen::Vector3d d_k =
      PointInCamera(camera, pose, theta_rad, delta_rad, position_correction_m, point_m);
  if (!IsInFront(d_k)) return false;
  const double f_px = camera.focal_m * (1.0 + focal_rel) / camera.pixel_m;
  pixel->x() = camera.cx_px - f_px * d_k.x() / d_k.z();
  pixel->y() = camera.cy_px + f_px * d_k.y() / d_k.z();
  return true;
}

CollinearityResidual::CollinearityResidual(const PinholeCamera& camera,
                                           const MeasuredPose& pose,
                                           const PixelObservation& observation)
    : c_ke_model_(camera.c_ek_model.transpose()),
      c_ej_measured_(pose.c_je_measured.transpose()),
      position_m_(pose.position_m) {
  CHECK_GT(camera.focal_m, 0.0);
  CHECK_GT(camera.pixel_m, 0.0);
  CHECK_GT(observation.sigma_px, 0.0);
  scale_ = camera.focal_m / (camera.pixel_m * observation.sigma_px);
  col_offset_ = (camera.cx_px - observation.col_px) / observation.sigma_px;
  row_offset_ = (camera.cy_px - observation.row_px) / observation.sigma_px;
}

bool CollinearityResidual::Evaluate(double const* const* parameters, double* residuals,
                                    double** jacobians) const {
  const Eigen::Map<const Eigen::Vector3d> theta(parameters[kTheta]);
  const double focal_rel = parameters[kFocal][0];
  const Eigen::Map<const Eigen::Vector3d> delta(parameters[kAttitude]);
  const Eigen::Map<const Eigen::Vector3d> position_correction(parameters[kPosition]);
  const Eigen::Map<const Eigen::Vector3d> point(parameters[kPoint]);

  const Eigen::Matrix3d exp_theta = ExpRotation(theta);
  const Eigen::Matrix3d exp_delta = ExpRotation(delta);
  const Eigen::Vector3d w_j = point - position_m_ - position_correction;
  const Eigen::Vector3d a = c_ej_measured_ * w_j;       // in E as measured
  const Eigen::Vector3d b = exp_delta.transpose() * a;  // in the true E
  const Eigen::Vector3d c = exp_theta * b;              // in E of the model mounting
  const Eigen::Vector3d d_k = c_ke_model_ * c;
  // Reject before writing anything: a point on or behind the camera plane has no pixel.
  if (!IsInFront(d_k)) return false;

  const double inv_d3 = 1.0 / d_k.z();
  const double x = d_k.x() * inv_d3;  // -u / f
  const double y = d_k.y() * inv_d3;  //  v / f
  const double k = scale_ * (1.0 + focal_rel);
  residuals[0] = col_offset_ - k * x;
  residuals[1] = row_offset_ + k * y;
  if (jacobians == nullptr) return true;

  if (jacobians[kFocal] != nullptr) {
    jacobians[kFocal][0] = -scale_ * x;
    jacobians[kFocal][1] = scale_ * y;
  }
  const bool need_b = jacobians[kAttitude] != nullptr ||
                      jacobians[kPosition] != nullptr || jacobians[kPoint] != nullptr;
  if (jacobians[kTheta] == nullptr && !need_b) return true;

  Matrix23 J_r_d;
  J_r_d << -k * inv_d3, 0.0, k * x * inv_d3,  //
      0.0, k * inv_d3, -k * y * inv_d3;
  const Matrix23 J_r_c = J_r_d * c_ke_model_;
  if (jacobians[kTheta] != nullptr) {
    const Matrix23 J_r_theta = -(J_r_c * Phi(c)) * LeftJacobian(theta);
    Eigen::Map<RowMajor23>{jacobians[kTheta]} = J_r_theta;
  }
  if (!need_b) return true;

  const Matrix23 J_r_b = J_r_c * exp_theta;
  if (jacobians[kAttitude] != nullptr) {
    // d b / d delta = Phi(b) J_l(-delta) = Phi(b) J_l(delta)^T.
    const Matrix23 J_r_delta = (J_r_b * Phi(b)) * LeftJacobian(delta).transpose();
    Eigen::Map<RowMajor23>{jacobians[kAttitude]} = J_r_delta;
  }
  if (jacobians[kPosition] != nullptr || jacobians[kPoint] != nullptr) {
    const Matrix23 J_r_w = (J_r_b * exp_delta.transpose()) * c_ej_measured_;
    if (jacobians[kPosition] != nullptr) {
      Eigen::Map<RowMajor23>{jacobians[kPosition]} = -J_r_w;
    }
    if (jacobians[kPoint] != nullptr) Eigen::Map<RowMajor23>{jacobians[kPoint]} = J_r_w;
  }
  return true;
}

}  // namespace boresight
