// Pitch and aiming geometry; the time solve is plain bisection because each pitch
// evaluation costs one ERFA C_JI and 60 of them are cheap next to the reliability.
#include "ba/sim/pointing.h"

#include <Eigen/Geometry>
#include <cmath>

#include "ba/geometry/wgs84.h"

namespace boresight {
namespace {

Eigen::Vector3d GeodeticNadir(const Eigen::Vector3d& r_j) {
  const Geodetic g = GeodeticFromEcef(r_j);
  return -EcefFromEnu(g.lat_rad, g.lon_rad).col(2);
}

}  // namespace

double PitchTo(const EarthFixedState& state, const Eigen::Vector3d& target_j) {
  const Eigen::Vector3d nadir = GeodeticNadir(state.r_j);
  const Eigen::Vector3d forward = (state.v_j - state.v_j.dot(nadir) * nadir).normalized();
  const Eigen::Vector3d los = (target_j - state.r_j).normalized();
  return std::atan2(los.dot(forward), los.dot(nadir));
}

Eigen::Matrix3d CameraAimedAt(const EarthFixedState& state,
                              const Eigen::Vector3d& aim_j) {
  const Eigen::Vector3d k3 = (state.r_j - aim_j).normalized();
  const Eigen::Vector3d k1 = (state.v_j - state.v_j.dot(k3) * k3).normalized();
  const Eigen::Vector3d k2 = k3.cross(k1);
  Eigen::Matrix3d c_jk;
  c_jk.col(0) = k1;
  c_jk.col(1) = k2;
  c_jk.col(2) = k3;
  return c_jk;
}

bool SolveTimeForPitch(const std::function<EarthFixedState(double)>& state_at,
                       const Eigen::Vector3d& target_j, double pitch_rad, double window_s,
                       double* dt_s, std::string* error) {
  double lo = -window_s, hi = window_s;  // pitch(lo) > pitch_rad > pitch(hi)
  const double p_lo = PitchTo(state_at(lo), target_j);
  const double p_hi = PitchTo(state_at(hi), target_j);
  if (!(p_lo > pitch_rad && pitch_rad > p_hi)) {
    *error = "expected a pitch the pass reaches within +-" + std::to_string(window_s) +
             " s of the epoch (" + std::to_string(p_hi * 180.0 / M_PI) + " to " +
             std::to_string(p_lo * 180.0 / M_PI) + " deg), found " +
             std::to_string(pitch_rad * 180.0 / M_PI) + " deg";
    return false;
  }
  // 64 halvings of 600 s reach 3e-17 s: far below the 1 us the times are rounded to.
  for (int i = 0; i < 64 && hi - lo > 1e-9; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (PitchTo(state_at(mid), target_j) > pitch_rad) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  *dt_s = 0.5 * (lo + hi);
  return true;
}

}  // namespace boresight
