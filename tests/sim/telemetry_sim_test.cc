// The simulator's telemetry mode: the streams interpolated at each true epoch give back
// the truth pose (noise free), the sample grid straddles the exposures, the
// Gauss-Markov error is correlated as its tau says, and the combinations that cannot be
// smooth are refused with the field.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ba/geometry/rotation.h"
#include "ba/model/exposure.h"
#include "ba/sim/paper_scenarios.h"
#include "ba/sim/simulator.h"

namespace boresight {
namespace {

ScenarioOptions TelemetryScenario() {
  ScenarioOptions o = PaperTable2();
  o.pointing_error_m = 0.0;
  o.telemetry = true;
  return o;
}

// With no star-tracker and GPS error and the model clock equal to the true one, the
// exposures interpolated from the streams are the truth poses: 4 Hz cubic attitude
// and 1 Hz 8-point Lagrange positions on a smooth pass are good to ~1e-10 rad and ~1e-6
// m; 1e-9 rad and 1e-4 m are the figures the clock test relies on.
TEST(TelemetrySimTest, StreamsInterpolateToTheTruthPose) {
  ScenarioOptions o = TelemetryScenario();
  o.star_tracker_error = false;
  o.gps_error = false;
  ImageSet set;
  SimulationReport r;
  std::string error;
  ASSERT_TRUE(Simulate(o, 5, 0, &set, &error, &r)) << error;
  ASSERT_TRUE(set.telemetry);
  std::vector<Exposure> exposures;
  ASSERT_TRUE(ComputeExposures(set, &exposures, &error)) << error;
  for (size_t k = 0; k < exposures.size(); ++k) {
    const double angle_rad =
        LogRotation(r.truth.image_c_je[k].transpose() * exposures[k].c_je).norm();
    EXPECT_LT(angle_rad, 1e-9) << k;
    EXPECT_LT((exposures[k].position_m - r.truth.image_position_j[k]).norm(), 1e-4) << k;
    EXPECT_TRUE(set.images[k].position_m.isZero(0.0));  // the pose is the streams'
  }
}

TEST(TelemetrySimTest, ClockOffsetGridAndGaussMarkov) {
  ScenarioOptions o = TelemetryScenario();
  o.clock_offset_true_s = 0.005;
  o.sigma_time_offset_s = 0.02;
  o.gm_sigma_rad = Eigen::Vector3d(1.0, 1.0, 2.0) * kArcsecToRad;
  o.gm_tau_s = 30.0;
  o.sigma_st_rad = Eigen::Vector3d::Constant(1e-3 * kArcsecToRad);  // GM dominates
  ImageSet set;
  SimulationReport r;
  std::string error;
  ASSERT_TRUE(Simulate(o, 5, 0, &set, &error, &r)) << error;
  EXPECT_EQ(set.cameras[0].sigma_time_offset_s, 0.02);
  ASSERT_TRUE(set.truth->cameras[0].time_offset_s);
  EXPECT_EQ(*set.truth->cameras[0].time_offset_s, 0.005);
  ASSERT_TRUE(set.telemetry->noise);
  const auto& att = set.telemetry->attitude.samples;
  for (size_t k = 0; k < set.images.size(); ++k) {
    // t_utc is the camera's clock: 5 ms before the true epoch.
    EXPECT_NEAR(SecondsBetween(set.images[k].time, r.truth.image_epoch[k]), 0.005, 1e-8);
    // At least 6 samples either side, none on the epoch (the grid is half a step off).
    EXPECT_GE(SecondsBetween(att.front().time, set.images[k].time), 6 * 0.25 - 1e-6);
    EXPECT_GE(SecondsBetween(r.truth.image_epoch[k], att.back().time), 6 * 0.25 - 1e-6);
    for (const AttitudeSample& s : att)
      EXPECT_GT(std::abs(SecondsBetween(s.time, r.truth.image_epoch[k])), 1e-3);
  }
  // Lag-one correlation of axis 3 over ~240 samples: exp(-0.25 / 30) = 0.9917; the
  // sample estimate of so slow a process is rough, so only "strongly correlated" and
  // "the stationary sd to within a factor" are asserted.
  const auto& e = r.truth.attitude_sample_error_rad;
  double c0 = 0.0, c1 = 0.0;
  for (size_t i = 0; i + 1 < e.size(); ++i) {
    c0 += e[i].z() * e[i].z();
    c1 += e[i].z() * e[i + 1].z();
  }
  EXPECT_GT(c1 / c0, 0.95);
  const double rms = std::sqrt(c0 / (e.size() - 1));
  EXPECT_GT(rms, 0.1 * o.gm_sigma_rad.z());
  EXPECT_LT(rms, 5.0 * o.gm_sigma_rad.z());
}

// The pitch manoeuvre turns the tracking camera about its cross-track axis K2 by a(t) =
// A sin(2 pi t / P): against the same pass without it (same seed, same epochs), each
// exposure's true C_JE differs by exactly that rotation (about C_EK K2 in E), and the
// body rate the streams give is tracking's turned by it plus a'(t) = rate cos(2 pi t /
// P) about that axis (to 2e-3 of the rate: the 4 Hz cubic's error on a 20 s swing).
TEST(TelemetrySimTest, AManoeuvreSwingsTheCameraAboutItsCrossTrackAxis) {
  ScenarioOptions o = TelemetryScenario();
  o.star_tracker_error = o.gps_error = false;
  ScenarioOptions wobbling = o;
  wobbling.wobble_rate_rad_s = 0.2 * kDegToRad;
  wobbling.wobble_period_s = 20.0;
  ImageSet set, set_w;
  SimulationReport r, r_w;
  std::string error;
  ASSERT_TRUE(Simulate(o, 5, 0, &set, &error, &r)) << error;
  ASSERT_TRUE(Simulate(wobbling, 5, 0, &set_w, &error, &r_w)) << error;
  std::vector<Exposure> e, e_w;
  ASSERT_TRUE(ComputeExposures(set, &e, &error)) << error;
  ASSERT_TRUE(ComputeExposures(set_w, &e_w, &error)) << error;
  const Eigen::Vector3d axis_e = r.truth.c_ek * Eigen::Vector3d::UnitY();
  const double omega = 2.0 * M_PI / wobbling.wobble_period_s;
  for (size_t k = 0; k < set.images.size(); ++k) {
    ASSERT_EQ(SecondsBetween(r.truth.image_epoch[k], r_w.truth.image_epoch[k]), 0.0);
    const double t = r.time_offset_s[k];
    const Eigen::Vector3d turn =
        LogRotation(r.truth.image_c_je[k].transpose() * r_w.truth.image_c_je[k]);
    EXPECT_LT((turn - wobbling.WobbleRad(t) * axis_e).norm(), 1e-12) << k;
    // C_JE' = C_JE Exp(a n): body rate' = Exp(-a n) rate + a' n.
    const double a = wobbling.WobbleRad(t);
    const Eigen::Vector3d expected =
        ExpRotation(-a * axis_e) * e[k].rate_rad_s +
        wobbling.wobble_rate_rad_s * std::cos(omega * t) * axis_e;
    EXPECT_LT((e_w[k].rate_rad_s - expected).norm(), 2e-3 * wobbling.wobble_rate_rad_s) << k;
  }
  wobbling.telemetry = false;
  EXPECT_FALSE(wobbling.IsValid(&error));
  EXPECT_NE(error.find("wobble_rate_deg_s"), std::string::npos) << error;
}

TEST(TelemetrySimTest, NonSmoothCombinationsAndStrayClockRefused) {
  std::string why;
  ScenarioOptions o = TelemetryScenario();
  o.pointing_error_m = 1200.0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("pointing_error_m"), std::string::npos) << why;
  o = TelemetryScenario();
  o.rolls_rad.assign(o.pitches_rad.size(), 0.01);
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("rolls_deg"), std::string::npos) << why;
  o = PaperTable1();
  o.clock_offset_true_s = 0.01;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("clock_offset_true_s"), std::string::npos) << why;
  o = TelemetryScenario();
  o.attitude_rate_hz = 0.0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("attitude_rate_hz"), std::string::npos) << why;
}

}  // namespace
}  // namespace boresight
