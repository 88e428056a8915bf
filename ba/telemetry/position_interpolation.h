// Interpolation of a position stream (GPS/orbit ephemeris samples) with its first two
// time derivatives: 8-point Lagrange over the samples around t, as orbit tools do, or
// cubic Hermite between the two neighbouring samples when velocities are given.
// Times are seconds from any reference, but keep it near the stream (e.g. its first
// sample): at 1e9 s one ulp of t is 1e-7 s, 0.8 mm along a low orbit.
#ifndef BORESIGHT_BA_TELEMETRY_POSITION_INTERPOLATION_H_
#define BORESIGHT_BA_TELEMETRY_POSITION_INTERPOLATION_H_

#include <Eigen/Core>
#include <string>
#include <vector>

namespace boresight {

struct PositionState {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration_mps2 = Eigen::Vector3d::Zero();
};

class PositionInterpolator {
 public:
  // Lagrange samples per evaluation (4 on each side of the interval holding t).
  static constexpr int kLagrangePoints = 8;

  // t_s strictly increasing and finite, one position per time (at least 2). Velocities
  // empty: Lagrange over the 8 samples around t (the 4 on each side of the interval
  // holding t, the window shifted inwards at the stream's ends; all samples when fewer
  // than 8). Otherwise one velocity per time: cubic Hermite between the two neighbouring
  // samples. Returns false with *error ("expected ..., found ...") on bad sizes or order.
  static bool Create(std::vector<double> t_s, std::vector<Eigen::Vector3d> position_m,
                     std::vector<Eigen::Vector3d> velocity_mps, PositionInterpolator* out,
                     std::string* error);

  // Position, velocity and acceleration at t_s: the interpolating polynomial and its
  // analytic first and second derivatives. Requires t_s within [front, back] (the caller
  // checks coverage, stream_coverage.h); outside, the end polynomial is extended.
  PositionState At(double t_s) const;

  bool has_velocity() const { return !velocity_mps_.empty(); }
  const std::vector<double>& times_s() const { return t_s_; }

 private:
  PositionState Lagrange(double t_s, int interval) const;
  PositionState Hermite(double t_s, int interval) const;

  std::vector<double> t_s_;
  std::vector<Eigen::Vector3d> position_m_;
  std::vector<Eigen::Vector3d> velocity_mps_;  // empty: Lagrange
};

}  // namespace boresight

#endif  // BORESIGHT_BA_TELEMETRY_POSITION_INTERPOLATION_H_
