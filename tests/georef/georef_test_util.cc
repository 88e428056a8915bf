// Simulated calibration and geo-referencing sets sharing one camera, for the georef
// tests.
#include "tests/georef/georef_test_util.h"

#include <gtest/gtest.h>

#include "ba/sim/paper_scenarios.h"

namespace boresight::testing {

ScenarioOptions Table3() { return PaperTable3(); }

ScenarioOptions Table4() { return PaperTable4(); }

ScenarioOptions NoiseFree(ScenarioOptions o) {
  o.star_tracker_error = false;
  o.gps_error = false;
  o.marker_error = false;
  o.rounding = false;
  o.centroid_sigma_px = 0.0;
  o.outlier_fraction = 0.0;
  return o;
}

ScenarioOptions JointScenario() {
  ScenarioOptions o;
  o.object_grid_n = 4;
  o.object_grid_side_m = 2000.0;
  return o;
}

std::vector<CameraCalibrationInput> TrueCalibration(const ImageSet& set,
                                                    const SimulationReport& report) {
  std::vector<CameraCalibrationInput> cal(set.cameras.size());
  for (CameraCalibrationInput& c : cal) {
    c.theta_rad = report.truth.theta_rad;
    c.focal_m = report.truth.focal_m;
  }
  return cal;
}

std::unique_ptr<GeorefCase> SimulateGeoref(const ScenarioOptions& options, uint64_t seed,
                                           int run) {
  auto c = std::make_unique<GeorefCase>();
  std::string error;
  EXPECT_TRUE(Simulate(options, seed, run, &c->set, &error, &c->report)) << error;
  EXPECT_TRUE(
      MakeGeorefContext(c->set, TrueCalibration(c->set, c->report), &c->context, &error))
      << error;
  return c;
}

}  // namespace boresight::testing
