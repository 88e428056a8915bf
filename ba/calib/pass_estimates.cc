// Passes by time gaps, each calibrated alone (see pass_estimates.h).
#include "ba/calib/pass_estimates.h"

#include <algorithm>
#include <cmath>

#include "ba/geometry/utc_time.h"

namespace boresight {

std::vector<PassEstimate> EstimatePerPass(const CalibrationData& data,
                                          const CeresCalibrationOptions& options,
                                          int camera) {
  const ImageSet& set = *data.set;
  std::vector<int> order;
  for (size_t i = 0; i < set.images.size(); ++i)
    if (set.images[i].camera == camera) order.push_back(static_cast<int>(i));
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return SecondsBetween(data.exposures[b].epoch, data.exposures[a].epoch) < 0.0;
  });
  std::vector<PassEstimate> passes;
  for (size_t k = 0; k < order.size(); ++k) {
    if (k == 0 || SecondsBetween(data.exposures[order[k - 1]].epoch,
                                 data.exposures[order[k]].epoch) > kPassGapS)
      passes.emplace_back();
    passes.back().images.push_back(order[k]);
  }
  for (PassEstimate& pass : passes) {
    double c = 0.0, s = 0.0;
    int with_u = 0;
    for (int i : pass.images) {
      pass.days += data.phases[i].days / pass.images.size();
      if (!data.phases[i].has_u) continue;
      c += std::cos(data.phases[i].u_rad);
      s += std::sin(data.phases[i].u_rad);
      ++with_u;
    }
    pass.has_u = with_u > 0 && std::hypot(c, s) > 0.0;
    if (pass.has_u) {
      const double u = std::atan2(s, c);
      pass.u_rad = u < 0.0 ? u + 2.0 * M_PI : u;
    }
    // This pass's sightings only; every other one left out of the problem.
    CeresCalibrationOptions o = options;
    o.theta_model = ThetaModel{};
    o.reject_sigma = 0.0;
    o.trace = false;
    o.excluded_sightings.assign(data.sightings.size(), true);
    int sightings = 0;
    for (size_t k = 0; k < data.sightings.size(); ++k)
      if (std::find(pass.images.begin(), pass.images.end(), data.sightings[k].image) !=
          pass.images.end()) {
        o.excluded_sightings[k] = false;
        ++sightings;
      }
    if (sightings == 0) continue;
    CalibrationResult r;
    std::string ignored;
    if (!SolveCeres(data, o, &r, &ignored) || !r.converged) continue;
    for (const CameraCalibration& cal : r.cameras)
      if (cal.camera == camera) {
        pass.ok = true;
        pass.theta_rad = cal.theta_rad;
        pass.covariance_rad2 = cal.covariance_rad2;
      }
  }
  return passes;
}

}  // namespace boresight
