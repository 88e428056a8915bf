// The clock observability check (ba/calib/clock_observability.h) against the full
// adjustment: with the nuisance known its sd of dt is the Ceres covariance's, with the
// GPS positions estimated it is a lower bound of it (its information an upper bound); a
// pass whose GPS positions are too loose to pin the along-track motion leaves dt to
// the attitude motion, which two images cannot tell from the angles: refused, or held
// with --hold_unobservable.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ba/calib/calibrate.h"
#include "ba/calib/clock_observability.h"
#include "ba/sim/paper_scenarios.h"
#include "calib_test_util.h"

namespace boresight {
namespace {

using testing::NoiseFree;
using testing::Simulated;

// Table 2's twelve images over a 3 x 3 field, tracking its centre, noise free, a 5 ms
// clock error with a 20 ms prior (as NoiseFreeTelemetryTest).
ScenarioOptions Telemetry(double sigma_gps_m, double sigma_time_offset_s,
                          ScenarioOptions base = PaperTable2(), int marker_grid = 3) {
  ScenarioOptions o = NoiseFree(base);
  o.pointing_error_m = 0.0;
  if (marker_grid > 0) {
    o.marker_grid_n = marker_grid;
    o.marker_grid_side_m = 5000.0;
  }
  o.telemetry = true;
  o.clock_offset_true_s = 0.005;
  o.sigma_time_offset_s = sigma_time_offset_s;
  o.sigma_gps_m = sigma_gps_m;
  o.theta_true_rad = Eigen::Vector3d(150.0, -240.0, 300.0) * kArcsecToRad;
  return o;
}

CeresCalibrationOptions OnlyThetaAndClock(bool positions) {
  CeresCalibrationOptions o;
  o.estimate_attitudes = false;
  o.estimate_points = false;
  o.estimate_focal = false;
  o.estimate_positions = positions;
  return o;
}

double CeresClockSd(const CalibrationData& data, const CeresCalibrationOptions& options) {
  CalibrationResult result;
  std::string error;
  EXPECT_TRUE(SolveCeres(data, options, &result, &error)) << error;
  if (result.cameras.empty() || !result.cameras[0].sd_time_offset_s) return NAN;
  return *result.cameras[0].sd_time_offset_s;
}

// Same model, same Jacobians (the analysis at the model, Ceres at the solution 300"
// away: a relative difference of order 1e-3), so the sds agree to 1 %.
TEST(ClockObservabilityTest, MatchesTheAdjustmentWithTheNuisanceKnown) {
  const auto c = Simulated(Telemetry(2.0, 0.02), 3, 0);
  const auto analysis = AnalyseClockObservability(c->data, {}, false);
  ASSERT_EQ(analysis.size(), 1u);
  const double ceres = CeresClockSd(c->data, OnlyThetaAndClock(false));
  EXPECT_NEAR(analysis[0].sd_s / ceres, 1.0, 0.01) << analysis[0].summary;
  EXPECT_FALSE(analysis[0].unobservable);
  EXPECT_EQ(analysis[0].along_image, -1);
  EXPECT_NE(analysis[0].summary.find("GPS positions taken as known"), std::string::npos);
}

// With the positions estimated the analysis keeps only their along-track axis: less
// nuisance than the adjustment, so an sd no larger than its (and the along-track
// correction is what takes most of dt's information: the sd grows from the case above).
TEST(ClockObservabilityTest, AlongTrackGpsIsALowerBoundOfTheAdjustment) {
  const auto c = Simulated(Telemetry(2.0, 0.02), 3, 0);
  const auto known = AnalyseClockObservability(c->data, {}, false);
  const auto analysis = AnalyseClockObservability(c->data, {}, true);
  ASSERT_EQ(analysis.size(), 1u);
  const double ceres = CeresClockSd(c->data, OnlyThetaAndClock(true));
  EXPECT_LE(analysis[0].sd_s, ceres * (1.0 + 1e-6)) << analysis[0].summary;
  EXPECT_GT(analysis[0].sd_s, 0.5 * ceres) << analysis[0].summary;
  EXPECT_GT(analysis[0].sd_s, known[0].sd_s);
  EXPECT_GE(analysis[0].along_image, 0);
  EXPECT_FALSE(analysis[0].unobservable) << analysis[0].summary;
  RecordProperty("summary", analysis[0].summary);
}

// Table 1's two images at +-2.5 deg of two markers, GPS sigmas of 10 km: each image may
// slide along the orbit, and what dt does to the attitude (rate dt, nearly one pitch in
// both images) the angles absorb. The data alone tell dt to ~0.8 s (Table 2's twelve
// images over 9 markers: 0.4 ms), far worse than its 1 ms prior: refused, naming it,
// or held at camera.csv's offset.
TEST(ClockObservabilityTest, LooseGpsLeavesTheClockUnobservable) {
  const auto c = Simulated(Telemetry(1e4, 0.001, PaperTable1(), 0), 3, 0);
  CalibrateOptions options;
  CalibrationRun run;
  std::string error;
  EXPECT_FALSE(RunCalibration(c->data, options, &run, &error));
  EXPECT_NE(error.find("camera 'CAM1': clock offset dt unobservable: its sd from the data "
                       "alone would be "),
            std::string::npos)
      << error;
  EXPECT_NE(error.find("--hold_unobservable"), std::string::npos) << error;
  options.hold_unobservable = true;
  ASSERT_TRUE(RunCalibration(c->data, options, &run, &error)) << error;
  ASSERT_EQ(run.held_clock.size(), 1u);
  EXPECT_TRUE(run.held_clock[0]);
  ASSERT_EQ(run.results.size(), 1u);
  EXPECT_FALSE(run.results[0].cameras[0].clock_estimated);
  EXPECT_EQ(run.results[0].cameras[0].time_offset_s, c->set.cameras[0].time_offset_s);
  ASSERT_EQ(run.clock_observability.size(), 1u);
  EXPECT_GT(run.clock_observability[0].sd_data_s, 0.1);
  RecordProperty("diagnostic", run.clock_observability[0].diagnostic);
}

}  // namespace
}  // namespace boresight
