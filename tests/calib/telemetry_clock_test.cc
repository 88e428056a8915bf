// End to end through the telemetry streams: the simulator writes attitude.csv and
// ephemeris.csv of a camera tracking its aim point, with a true clock offset; the
// calibration interpolates the streams at the model epochs and estimates the clock
// correction dt with the boresight angles. Noise free, so the figures are those of the
// model chain (interpolation, second-order clock shift), not of any error source.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "ba/calib/ceres_calibration.h"
#include "ba/sim/paper_scenarios.h"
#include "calib_test_util.h"

namespace boresight {
namespace {

using testing::ErrorArcsec;
using testing::NoiseFree;
using testing::Simulated;

// Table 2's twelve images from +25 to -25 deg over a 3 x 3 marker field (2 markers on
// the track would leave the clock's perspective signature to one baseline), every
// error source off, the camera tracking the field's centre, boresight truth of a few
// arcmin.
ScenarioOptions NoiseFreeTelemetry(double clock_offset_true_s, double sigma_time_offset_s) {
  ScenarioOptions o = NoiseFree(PaperTable2());
  o.pointing_error_m = 0.0;
  o.marker_grid_n = 3;
  o.marker_grid_side_m = 5000.0;
  o.telemetry = true;
  o.clock_offset_true_s = clock_offset_true_s;
  o.sigma_time_offset_s = sigma_time_offset_s;
  o.theta_true_rad = Eigen::Vector3d(150.0, -240.0, 300.0) * kArcsecToRad;
  return o;
}

struct ClockFit {
  Eigen::Vector3d theta_error_arcsec = Eigen::Vector3d::Zero();
  double dt_error_s = 0.0;  // estimated total offset - true total offset
  bool clock_estimated = false;
  double prior_pull_s = 0.0;  // the error the dt prior alone explains (linear theory)
};

std::string Sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.4e", v);
  return buf;
}

ClockFit Calibrate(const ScenarioOptions& scenario) {
  const auto c = Simulated(scenario, 3, 0);
  CalibrationResult result;
  std::string error;
  ClockFit fit;
  EXPECT_TRUE(SolveCeres(c->data, CeresCalibrationOptions{}, &result, &error)) << error;
  if (result.cameras.empty()) return fit;
  fit.theta_error_arcsec = ErrorArcsec(result, *c);
  fit.dt_error_s = result.cameras[0].time_offset_s - c->report.truth.time_offset_s;
  fit.clock_estimated = result.cameras[0].clock_estimated;
  if (fit.clock_estimated && result.cameras[0].sd_time_offset_s) {
    // The prior dt ~ N(0, sigma) pulls the estimate toward 0 by the share of the
    // posterior information it holds: error = -dt_true (sd_post / sigma)^2.
    const double share = std::pow(*result.cameras[0].sd_time_offset_s /
                                      scenario.sigma_time_offset_s, 2);
    fit.prior_pull_s = -scenario.clock_offset_true_s * share;
  }
  return fit;
}

// The "done when": dt within 1 us and theta within 1e-4 arcsec of the truth.
// 1 us moves a 7.5 km/s orbit by 7.5 mm and the tracking attitude by ~1e-8 rad: far
// above the interpolation error of 4 Hz attitude (cubic) and 1 Hz position (8-point
// Lagrange) on a smooth pass and the neglected third order of the clock shift at 5 ms.
TEST(NoiseFreeTelemetryTest, RecoversFiveMillisecondClockOffsetAndTheta) {
  const ClockFit fit = Calibrate(NoiseFreeTelemetry(0.005, 0.02));
  ASSERT_TRUE(fit.clock_estimated);
  EXPECT_LT(std::abs(fit.dt_error_s), 1e-6) << fit.dt_error_s;
  EXPECT_LT(fit.theta_error_arcsec.cwiseAbs().maxCoeff(), 1e-4)
      << fit.theta_error_arcsec.transpose();
  // The remaining dt error is the prior's pull, not a model error: with 1e-3 px
  // observations the per-image attitude and GPS nuisances leave dt an sd of ~0.26 ms,
  // so the 20 ms prior holds 1.7e-4 of the information and pulls 5 ms by ~0.87 us.
  // What the pull does not explain is the model chain's floor (interpolation, the
  // second-order shift): ~1e-8 s measured; 5e-8 s leaves room for the linear theory.
  EXPECT_NEAR(fit.dt_error_s, fit.prior_pull_s, 5e-8);
  RecordProperty("dt_error_s", Sci(fit.dt_error_s));
  RecordProperty("dt_prior_pull_s", Sci(fit.prior_pull_s));
  RecordProperty("theta_error_max_arcsec", Sci(fit.theta_error_arcsec.cwiseAbs().maxCoeff()));
}

// A 10 ms clock error held at 0 (sigma_time_offset_s = 0) biases theta: the poses are
// those of 10 ms earlier, 75 m along the orbit, re-aimed at the field, so the bias is
// the perspective change, not the 0.1 mrad of attitude motion (tracking keeps the
// field's centre where it was). Estimating dt removes it to the noise-free floor.
TEST(IgnoredClockOffsetTest, BiasesThetaAndEstimatingTheOffsetRemovesIt) {
  const ClockFit ignored = Calibrate(NoiseFreeTelemetry(0.010, 0.0));
  const ClockFit estimated = Calibrate(NoiseFreeTelemetry(0.010, 0.02));
  EXPECT_FALSE(ignored.clock_estimated);
  ASSERT_TRUE(estimated.clock_estimated);
  const double bias_arcsec = ignored.theta_error_arcsec.cwiseAbs().maxCoeff();
  // The bias must be far above the noise-free floor (1e-4") for the comparison to mean
  // anything; estimating dt must bring theta back under that floor.
  EXPECT_GT(bias_arcsec, 1e-2) << ignored.theta_error_arcsec.transpose();
  EXPECT_NEAR(ignored.dt_error_s, -0.010, 1e-12);
  EXPECT_LT(estimated.theta_error_arcsec.cwiseAbs().maxCoeff(), 1e-4)
      << estimated.theta_error_arcsec.transpose();
  // dt itself is off by the prior's pull (twice the 5 ms case's: ~1.7 us), see above.
  EXPECT_NEAR(estimated.dt_error_s, estimated.prior_pull_s, 5e-8);
  for (int i = 0; i < 3; ++i)
    RecordProperty("ignored_bias_t" + std::to_string(i + 1) + "_arcsec",
                   Sci(ignored.theta_error_arcsec[i]));
  RecordProperty("estimated_dt_error_s", Sci(estimated.dt_error_s));
}

}  // namespace
}  // namespace boresight
