// C1 interpolation of a star-tracker attitude stream (C_IE or C_JE samples) with the
// body rate and its derivative. In [t_k, t_k+1]: C(t) = C_k Exp(phi(t)), phi the cubic
// Hermite with phi(t_k) = 0, phi'(t_k) = omega_k, phi(t_k+1) = Log(C_k^T C_k+1),
// phi'(t_k+1) = J_r(phi_k+1)^{-1} omega_k+1, where omega_k is the body rate at sample k
// (frame E: C(t_k + h) ~ C_k Exp(omega_k h)) from its neighbours by a quadratic; so the
// rate J_r(phi) phi' is continuous across samples. Times in seconds, rates rad/s.
#ifndef BORESIGHT_BA_TELEMETRY_ATTITUDE_INTERPOLATION_H_
#define BORESIGHT_BA_TELEMETRY_ATTITUDE_INTERPOLATION_H_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <string>
#include <vector>

namespace boresight {

struct AttitudeState {
  Eigen::Matrix3d c = Eigen::Matrix3d::Identity();  // the rotation (C_IE or C_JE) at t
  // Body rate in E: C^T dC/dt = Phi(rate).
  Eigen::Vector3d rate_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d rate_dot_rad_s2 = Eigen::Vector3d::Zero();  // d(rate)/dt
};

class AttitudeInterpolator {
 public:
  // Consecutive samples further apart than this are refused: the end rates use rotation
  // vectors over two intervals, which must stay below pi to be unambiguous.
  static constexpr double kMaxStepRad = 0.5 * M_PI;

  // t_s strictly increasing and finite, one quaternion per time (Hamilton, mapping like
  // its matrix, see ba/geometry/rotation.h; normalised here), at least 2 samples. The
  // sign of each quaternion does not matter (rotations are compared as matrices).
  // Rates at the samples: the derivative at t_k of the quadratic through the rotation
  // vectors of the neighbours relative to sample k (any spacing); one-sided, second
  // order, at the two ends; a constant rate with 2 samples. False with *error
  // ("expected ..., found ...") on bad sizes, order, non-finite or zero quaternions, or
  // a step above kMaxStepRad.
  static bool Create(std::vector<double> t_s, std::vector<Eigen::Quaterniond> q,
                     AttitudeInterpolator* out, std::string* error);

  // The rotation, body rate and its derivative at t_s. Requires t_s within [front,
  // back] (the caller checks coverage, stream_coverage.h); outside, the end cubic is
  // extended. The rate is exact for the interpolant (J_r(phi) phi'); rate_dot is
  // J_r phi'' + (dJ_r/dt) phi', and is not continuous across samples (C1 only).
  AttitudeState At(double t_s) const;

  // The body rate the interpolant has at sample k (rad/s, frame E).
  const Eigen::Vector3d& SampleRate(int k) const { return rate_rad_s_[k]; }
  const std::vector<double>& times_s() const { return t_s_; }

 private:
  std::vector<double> t_s_;
  std::vector<Eigen::Matrix3d> c_;             // per sample
  std::vector<Eigen::Vector3d> rate_rad_s_;    // omega_k, per sample
  std::vector<Eigen::Vector3d> phi_next_rad_;  // Log(C_k^T C_k+1), per interval
  std::vector<Eigen::Vector3d> phi_dot_end_;   // J_r(phi_next)^-1 omega_k+1, per interval
};

}  // namespace boresight

#endif  // BORESIGHT_BA_TELEMETRY_ATTITUDE_INTERPOLATION_H_
