// Analytic Jacobians of the direction residual by the chain rule through
// e_K (K) -> g = C_EK* e_K (E*) -> h = Exp(-theta) g (E) -> m = Exp(delta) h -> C_JE* m,
// and e_J = y / |y|, y = O - P, with d(Exp(x) y)/dx = -Phi(Exp(x) y) J_l(x).
#include "residuals/direction_residual.h"

#include <glog/logging.h>

#include <cmath>

#include "ba/geometry/rotation.h"

namespace boresight {
namespace {
using RowMajor33 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
}  // namespace

DirectionResidual::DirectionResidual(const PinholeCamera& camera,
                                     const MeasuredPose& pose, double col_px,
                                     double row_px, double sigma_rad)
    : c_ek_model_(camera.c_ek_model),
      c_je_measured_(pose.c_je_measured),
      position_m_(pose.position_m),
      u_m_((col_px - camera.cx_px) * camera.pixel_m),
      minus_v_m_(-(row_px - camera.cy_px) * camera.pixel_m),
      focal_m_(camera.focal_m) {
  CHECK_GT(camera.focal_m, 0.0);
  CHECK_GT(camera.pixel_m, 0.0);
  CHECK_GT(sigma_rad, 0.0);
  inv_sigma_ = 1.0 / sigma_rad;
}

bool DirectionResidual::Evaluate(double const* const* parameters, double* residuals,
                                 double** jacobians) const {
  const Eigen::Map<const Eigen::Vector3d> theta(parameters[kTheta]);
  const double focal_rel = parameters[kFocal][0];
  const Eigen::Map<const Eigen::Vector3d> delta(parameters[kAttitude]);
  const Eigen::Map<const Eigen::Vector3d> position_correction(parameters[kPosition]);
  const Eigen::Map<const Eigen::Vector3d> point(parameters[kPoint]);

  const Eigen::Vector3d y_j = position_m_ + position_correction - point;  // P -> O
  const double range = y_j.norm();
  if (!(range > 0.0)) return false;  // also rejects NaN
  const Eigen::Vector3d e_j = y_j / range;

  const Eigen::Vector3d q_k(u_m_, minus_v_m_, -focal_m_ * (1.0 + focal_rel));
  const double q_norm = q_k.norm();
  const Eigen::Vector3d e_k = -q_k / q_norm;
  const Eigen::Matrix3d exp_theta = ExpRotation(theta);
  const Eigen::Matrix3d exp_delta = ExpRotation(delta);
  const Eigen::Vector3d g = c_ek_model_ * e_k;           // e in E as modelled
  const Eigen::Vector3d h = exp_theta.transpose() * g;   // e in the true E
  const Eigen::Vector3d m = exp_delta * h;               // e in E as measured
  const Eigen::Vector3d e_j_model = c_je_measured_ * m;  // e_J*
  Eigen::Map<Eigen::Vector3d>{residuals} = (e_j_model - e_j) * inv_sigma_;
  if (jacobians == nullptr) return true;

  const bool need_h = jacobians[kTheta] != nullptr || jacobians[kFocal] != nullptr;
  if (need_h) {
    const Eigen::Matrix3d J_r_h = (c_je_measured_ * exp_delta) * inv_sigma_;
    if (jacobians[kTheta] != nullptr) {
      // d h / d theta = Phi(h) J_l(-theta) = Phi(h) J_l(theta)^T.
      Eigen::Map<RowMajor33>{jacobians[kTheta]} =
          (J_r_h * Phi(h)) * LeftJacobian(theta).transpose();
    }
    if (jacobians[kFocal] != nullptr) {
      // d e_K / d f = (I - e_K e_K^T) k3 / |q|, and d f / d df = f0.
      const Eigen::Vector3d J_ek_df =
          (focal_m_ / q_norm) * (Eigen::Vector3d::UnitZ() - e_k.z() * e_k);
      Eigen::Map<Eigen::Vector3d>{jacobians[kFocal]} =
          J_r_h * (exp_theta.transpose() * (c_ek_model_ * J_ek_df));
    }
  }
  if (jacobians[kAttitude] != nullptr) {
    Eigen::Map<RowMajor33>{jacobians[kAttitude]} =
        -(c_je_measured_ * Phi(m)) * (LeftJacobian(delta) * inv_sigma_);
  }
  if (jacobians[kPosition] != nullptr || jacobians[kPoint] != nullptr) {
    // d e_J / d y = (I - e_J e_J^T) / |y|; y = R* + dR - P.
    const Eigen::Matrix3d J_r_p =
        (Eigen::Matrix3d::Identity() - e_j * e_j.transpose()) * (inv_sigma_ / range);
    if (jacobians[kPosition] != nullptr) {
      Eigen::Map<RowMajor33>{jacobians[kPosition]} = -J_r_p;
    }
    if (jacobians[kPoint] != nullptr) Eigen::Map<RowMajor33>{jacobians[kPoint]} = J_r_p;
  }
  return true;
}

bool EvaluateDirectionEquation(const PinholeCamera& camera, const MeasuredPose& pose,
                               double col_px, double row_px,
                               const Eigen::Vector3d& theta_rad, double focal_rel,
                               const Eigen::Vector3d& delta_rad,
                               const Eigen::Vector3d& position_correction_m,
                               const Eigen::Vector3d& point_m,
                               DirectionLinearization* equation) {
  const DirectionResidual residual(camera, pose, col_px, row_px, /*sigma_rad=*/1.0);
  const double* parameters[] = {theta_rad.data(), &focal_rel, delta_rad.data(),
                                position_correction_m.data(), point_m.data()};
  Eigen::Vector3d z;
  RowMajor33 J_z_theta;
  double* jacobians[] = {J_z_theta.data(), nullptr, nullptr, nullptr, nullptr};
  if (!residual.Evaluate(parameters, z.data(), jacobians)) return false;
  equation->z = z;
  equation->g = -J_z_theta;
  return true;
}

}  // namespace boresight
