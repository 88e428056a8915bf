// The paper's Table 1 and Table 2 scenarios and their noise-free variants for the
// calibration tests.
#include "calib_test_util.h"

#include <gtest/gtest.h>

#include "ba/sim/paper_scenarios.h"

namespace boresight::testing {

ScenarioOptions Table1() { return PaperTable1(); }

ScenarioOptions Table2() { return PaperTable2(); }

ScenarioOptions NoiseFree(ScenarioOptions o) {
  o.star_tracker_error = false;
  o.gps_error = false;
  o.marker_error = false;
  o.rounding = false;
  o.focal_error = false;
  o.centroid_sigma_px = 0.0;
  o.outlier_fraction = 0.0;
  return o;
}

std::unique_ptr<SimulatedCase> Simulated(const ScenarioOptions& options, uint64_t seed,
                                         int run) {
  auto c = std::make_unique<SimulatedCase>();
  std::string error;
  EXPECT_TRUE(Simulate(options, seed, run, &c->set, &error, &c->report)) << error;
  EXPECT_TRUE(BuildCalibrationData(c->set, &c->data, &error)) << error;
  return c;
}

Eigen::Vector3d ErrorArcsec(const CalibrationResult& result, const SimulatedCase& c) {
  return (result.cameras.at(0).theta_rad - c.report.truth.theta_rad) * kRadToArcsec;
}

}  // namespace boresight::testing
