// Days and argument of latitude per exposure (see orbit_phase.h).
#include "ba/model/orbit_phase.h"

#include <cmath>

#include "ba/geometry/argument_of_latitude.h"
#include "ba/geometry/earth_orientation.h"
#include "ba/geometry/utc_time.h"
#include "ba/model/theta_model.h"

namespace boresight {

UtcTime EarliestEpoch(const std::vector<Exposure>& exposures) {
  size_t first = 0;
  for (size_t i = 1; i < exposures.size(); ++i)
    if (SecondsBetween(exposures[first].epoch, exposures[i].epoch) < 0.0) first = i;
  return exposures.at(first).epoch;
}

bool ComputeOrbitPhases(const ImageSet& set, const std::vector<Exposure>& exposures,
                        std::vector<OrbitPhase>* phases, std::string* error,
                        const UtcTime* t0) {
  const size_t n = exposures.size();
  phases->assign(n, OrbitPhase{});
  if (n == 0) return true;
  const UtcTime start = t0 != nullptr ? *t0 : EarliestEpoch(exposures);
  std::vector<Eigen::Vector3d> r_i(n), v_i(n);
  for (size_t i = 0; i < n; ++i) {
    const Exposure& e = exposures[i];
    EarthOrientation eop;
    if (!set.eop.At(e.epoch, &eop, error)) {
      *error = "image '" + set.images[i].id + "': " + *error;
      return false;
    }
    const Eigen::Matrix3d c_ij = CelestialToTerrestrial(e.epoch, eop).transpose();
    r_i[i] = c_ij * e.position_m;
    v_i[i] = c_ij * (e.velocity_mps + EarthRotationRateItrs(eop).cross(e.position_m));
    (*phases)[i].days = SecondsBetween(start, e.epoch) / kSecondsPerDay;
  }
  for (size_t i = 0; i < n; ++i) {
    OrbitPhase& phase = (*phases)[i];
    Eigen::Vector3d ahead = Eigen::Vector3d::Zero();
    if (!exposures[i].velocity_mps.isZero(0.0)) {
      ahead = v_i[i];
    } else {
      // The nearest other exposure in time with a distinct position; the one after
      // lies ahead, the one before behind.
      double best = kPhaseNeighbourS;
      for (size_t j = 0; j < n; ++j) {
        if (j == i) continue;
        const double dt = SecondsBetween(exposures[i].epoch, exposures[j].epoch);
        if (dt == 0.0 || std::fabs(dt) > best) continue;
        best = std::fabs(dt);
        ahead = dt > 0.0 ? Eigen::Vector3d(r_i[j]) : Eigen::Vector3d(-r_i[j]);
      }
      // -r_j "ahead" of r_i: r_i x (-r_j) = r_j x r_i, the normal of the motion j -> i.
    }
    if (!ahead.isZero(0.0)) phase.has_u = ArgumentOfLatitude(r_i[i], ahead, &phase.u_rad);
  }
  return true;
}

}  // namespace boresight
