// Sample rates from quadratics on relative rotation vectors, then one cubic Hermite per
// interval on the rotation vector relative to its first sample.
#include "ba/telemetry/attitude_interpolation.h"

#include <cmath>

#include "ba/geometry/rotation.h"
#include "ba/telemetry/cubic_hermite.h"
#include "ba/telemetry/stream_coverage.h"

namespace boresight {
namespace {

// The slope at 0 of the quadratic p(s) = a s + b s^2 through (0, 0), (s1, p1), (s2, p2),
// with s1, s2 distinct, non-zero and of any sign: the central (s1 < 0 < s2) and
// one-sided (both of one sign) second-order rates alike.
Eigen::Vector3d QuadraticSlopeAtZero(double s1, const Eigen::Vector3d& p1, double s2,
                                     const Eigen::Vector3d& p2) {
  return (s2 * s2 * p1 - s1 * s1 * p2) / (s1 * s2 * (s2 - s1));
}

}  // namespace

bool AttitudeInterpolator::Create(std::vector<double> t_s,
                                  std::vector<Eigen::Quaterniond> q,
                                  AttitudeInterpolator* out, std::string* error) {
  if (q.size() != t_s.size()) {
    *error = "expected one quaternion per sample time (" + std::to_string(t_s.size()) +
             "), found " + std::to_string(q.size());
    return false;
  }
  if (!CheckSampleTimes(t_s, error)) return false;
  const int n = static_cast<int>(t_s.size());
  std::vector<Eigen::Matrix3d> c(n);
  for (int k = 0; k < n; ++k) {
    const double norm = q[k].norm();
    if (!std::isfinite(norm) || norm == 0.0) {
      *error = "expected a finite non-zero quaternion, found norm " +
               std::to_string(norm) + " at sample " + std::to_string(k);
      return false;
    }
    c[k] = q[k].normalized().toRotationMatrix();
  }
  std::vector<Eigen::Vector3d> phi_next(n - 1);
  for (int k = 0; k + 1 < n; ++k) {
    phi_next[k] = LogRotation(c[k].transpose() * c[k + 1]);
    if (phi_next[k].norm() > kMaxStepRad) {
      *error = "expected consecutive attitude samples at most " +
               std::to_string(kMaxStepRad * 180.0 / M_PI) + " deg apart, found " +
               std::to_string(phi_next[k].norm() * 180.0 / M_PI) +
               " deg between samples " + std::to_string(k) + " and " +
               std::to_string(k + 1);
      return false;
    }
  }

  std::vector<Eigen::Vector3d> rate(n);
  if (n == 2) {
    rate[0] = rate[1] = phi_next[0] / (t_s[1] - t_s[0]);
  } else {
    // Log(C_k^T C_k-1) = -Log(C_k-1^T C_k): the transpose has the opposite rotation
    // vector (its axis is fixed by both frames).
    for (int k = 1; k + 1 < n; ++k) {
      rate[k] = QuadraticSlopeAtZero(t_s[k - 1] - t_s[k], -phi_next[k - 1],
                                     t_s[k + 1] - t_s[k], phi_next[k]);
    }
    rate[0] = QuadraticSlopeAtZero(t_s[1] - t_s[0], phi_next[0], t_s[2] - t_s[0],
                                   LogRotation(c[0].transpose() * c[2]));
    rate[n - 1] = QuadraticSlopeAtZero(t_s[n - 2] - t_s[n - 1], -phi_next[n - 2],
                                       t_s[n - 3] - t_s[n - 1],
                                       LogRotation(c[n - 1].transpose() * c[n - 3]));
  }

  // The end slope that makes J_r(phi) phi' equal omega_k+1 at t_k+1, where the next
  // interval starts with phi = 0 and phi' = omega_k+1.
  std::vector<Eigen::Vector3d> phi_dot_end(n - 1);
  for (int k = 0; k + 1 < n; ++k) {
    phi_dot_end[k] = RightJacobianInverse(phi_next[k]) * rate[k + 1];
  }

  out->t_s_ = std::move(t_s);
  out->c_ = std::move(c);
  out->rate_rad_s_ = std::move(rate);
  out->phi_next_rad_ = std::move(phi_next);
  out->phi_dot_end_ = std::move(phi_dot_end);
  return true;
}

AttitudeState AttitudeInterpolator::At(double t_s) const {
  const int k = IntervalIndex(t_s_, t_s);
  const CubicHermiteValue phi =
      EvaluateCubicHermite(Eigen::Vector3d::Zero(), rate_rad_s_[k], phi_next_rad_[k],
                           phi_dot_end_[k], t_s_[k + 1] - t_s_[k], t_s - t_s_[k]);
  const Eigen::Matrix3d jr = RightJacobian(phi.value);
  AttitudeState state;
  state.c = c_[k] * ExpRotation(phi.value);
  state.rate_rad_s = jr * phi.first;
  state.rate_dot_rad_s2 =
      jr * phi.second + RightJacobianTimeDerivative(phi.value, phi.first) * phi.first;
  return state;
}

}  // namespace boresight
