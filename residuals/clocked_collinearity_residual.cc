// The clocked residual as a shifted pose plus the plain residual: the model lives once,
// in CollinearityResidual, and this file adds only the pose's motion and the dt column.
#include "residuals/clocked_collinearity_residual.h"

#include "ba/geometry/rotation.h"

namespace boresight {
namespace {

// phi(dt) = rate dt + rate_dot dt^2 / 2 and its derivative.
Eigen::Vector3d ClockRotation(const MeasuredPose& pose, double dt) {
  return dt * (pose.rate_rad_s + (0.5 * dt) * pose.rate_dot_rad_s2);
}

}  // namespace

MeasuredPose ShiftedPose(const MeasuredPose& pose, double dt_s) {
  MeasuredPose out = pose;
  if (dt_s == 0.0) return out;  // keep every bit: Exp(0) is exact, products may not be
  out.c_je_measured = pose.c_je_measured * ExpRotation(ClockRotation(pose, dt_s));
  out.position_m = pose.position_m +
                   dt_s * (pose.velocity_mps + (0.5 * dt_s) * pose.acceleration_mps2);
  return out;
}

ClockedCollinearityResidual::ClockedCollinearityResidual(const PinholeCamera& camera,
                                                         const MeasuredPose& pose,
                                                         const PixelObservation& observation)
    : camera_(camera), pose_(pose), observation_(observation) {
  const CollinearityResidual check(camera, pose, observation);  // its CHECKs
  (void)check;
}

bool ClockedCollinearityResidual::Evaluate(double const* const* parameters,
                                           double* residuals, double** jacobians) const {
  const double dt = parameters[kClock][0];
  const MeasuredPose shifted = ShiftedPose(pose_, dt);
  const CollinearityResidual plain(camera_, shifted, observation_);
  const bool need_clock = jacobians != nullptr && jacobians[kClock] != nullptr;
  // The dt column is J_r_P times the point's motion relative to the camera, so the point
  // block's Jacobian is computed even when Ceres does not ask for it.
  Eigen::Matrix<double, 2, 3, Eigen::RowMajor> J_r_P;
  double* inner[6] = {nullptr, nullptr, nullptr, nullptr, nullptr, nullptr};
  if (jacobians != nullptr)
    for (int k = 0; k < 6; ++k) inner[k] = jacobians[k];
  if (need_clock && inner[CollinearityResidual::kPoint] == nullptr)
    inner[CollinearityResidual::kPoint] = J_r_P.data();
  if (!plain.Evaluate(parameters, residuals, jacobians != nullptr ? inner : nullptr))
    return false;
  if (!need_clock) return true;
  if (inner[CollinearityResidual::kPoint] != J_r_P.data())
    J_r_P = Eigen::Map<const Eigen::Matrix<double, 2, 3, Eigen::RowMajor>>(
        inner[CollinearityResidual::kPoint]);

  const Eigen::Map<const Eigen::Vector3d> dr(parameters[CollinearityResidual::kPosition]);
  const Eigen::Map<const Eigen::Vector3d> point(parameters[CollinearityResidual::kPoint]);
  const Eigen::Vector3d phi = ClockRotation(pose_, dt);
  const Eigen::Vector3d phi_dot = pose_.rate_rad_s + dt * pose_.rate_dot_rad_s2;
  const Eigen::Vector3d r_dot = pose_.velocity_mps + dt * pose_.acceleration_mps2;
  const Eigen::Vector3d u = pose_.c_je_measured.transpose() * (point - shifted.position_m - dr);
  // The direction O -> P in J moves by C_JE* Phi(u) J_l(phi) phi' (the attitude) minus
  // R*' (the position) per second of dt; J_r_P maps a change of P - O to the residual.
  const Eigen::Vector3d motion_j =
      pose_.c_je_measured * u.cross(LeftJacobian(phi) * phi_dot) - r_dot;
  const Eigen::Vector2d column = J_r_P * motion_j;
  jacobians[kClock][0] = column.x();
  jacobians[kClock][1] = column.y();
  return true;
}

}  // namespace boresight
