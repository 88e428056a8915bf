// Lagrange in product form on times relative to t (no power basis, no absolute times)
// and on positions relative to a window sample, so that 1e7 m positions keep their
// sub-millimetre differences; Hermite through the shared cubic.
#include "ba/telemetry/position_interpolation.h"

#include <algorithm>
#include <cmath>

#include "ba/telemetry/cubic_hermite.h"
#include "ba/telemetry/stream_coverage.h"

namespace boresight {
namespace {

bool AllFinite(const std::vector<Eigen::Vector3d>& v, const char* what,
               std::string* error) {
  for (size_t k = 0; k < v.size(); ++k) {
    if (!v[k].allFinite()) {
      *error = std::string("expected finite ") + what +
               ", found a non-finite one at sample " + std::to_string(k);
      return false;
    }
  }
  return true;
}

}  // namespace

bool PositionInterpolator::Create(std::vector<double> t_s,
                                  std::vector<Eigen::Vector3d> position_m,
                                  std::vector<Eigen::Vector3d> velocity_mps,
                                  PositionInterpolator* out, std::string* error) {
  if (position_m.size() != t_s.size()) {
    *error = "expected one position per sample time (" + std::to_string(t_s.size()) +
             "), found " + std::to_string(position_m.size());
    return false;
  }
  if (!velocity_mps.empty() && velocity_mps.size() != t_s.size()) {
    *error = "expected no velocities or one per sample time (" +
             std::to_string(t_s.size()) + "), found " +
             std::to_string(velocity_mps.size());
    return false;
  }
  if (!CheckSampleTimes(t_s, error) || !AllFinite(position_m, "positions", error) ||
      !AllFinite(velocity_mps, "velocities", error)) {
    return false;
  }
  out->t_s_ = std::move(t_s);
  out->position_m_ = std::move(position_m);
  out->velocity_mps_ = std::move(velocity_mps);
  return true;
}

PositionState PositionInterpolator::At(double t_s) const {
  const int interval = IntervalIndex(t_s_, t_s);
  return has_velocity() ? Hermite(t_s, interval) : Lagrange(t_s, interval);
}

PositionState PositionInterpolator::Lagrange(double t_s, int interval) const {
  const int n = static_cast<int>(t_s_.size());
  const int m = std::min(n, kLagrangePoints);
  // Samples interval-3 .. interval+4: the window changes only at a sample, where every
  // window interpolates exactly, so the position stays continuous.
  const int first = std::clamp(interval - (kLagrangePoints / 2 - 1), 0, n - m);
  const Eigen::Vector3d& reference = position_m_[first + m / 2];
  PositionState state;
  for (int i = first; i < first + m; ++i) {
    // prod_{j != i} (t - t_j) and its first two derivatives, by the product rule one
    // factor at a time; the denominator prod_{j != i} (t_i - t_j).
    double p = 1.0, p1 = 0.0, p2 = 0.0, denominator = 1.0;
    for (int j = first; j < first + m; ++j) {
      if (j == i) continue;
      const double x = t_s - t_s_[j];
      p2 = p2 * x + 2.0 * p1;
      p1 = p1 * x + p;
      p = p * x;
      denominator *= t_s_[i] - t_s_[j];
    }
    const Eigen::Vector3d dp = position_m_[i] - reference;
    state.position_m += (p / denominator) * dp;
    state.velocity_mps += (p1 / denominator) * dp;
    state.acceleration_mps2 += (p2 / denominator) * dp;
  }
  // The basis sums to 1 and its derivatives to 0, so the reference enters only here.
  state.position_m += reference;
  return state;
}

PositionState PositionInterpolator::Hermite(double t_s, int interval) const {
  const int k = interval;
  const CubicHermiteValue v =
      EvaluateCubicHermite(position_m_[k], velocity_mps_[k], position_m_[k + 1],
                           velocity_mps_[k + 1], t_s_[k + 1] - t_s_[k], t_s - t_s_[k]);
  return {v.value, v.first, v.second};
}

}  // namespace boresight
