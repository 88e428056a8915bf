// Degenerate data, detected and named: a marker behind the camera (refused before any
// solve), an image without markers (warned with its id), initial angles of 10 deg
// (Ceres still recovers them; the run warns that equation (1)'s solvers are unreliable).
#include <gtest/gtest.h>

#include "ba/calib/calibrate.h"
#include "calib_test_util.h"

namespace boresight {
namespace {

bool AnyWarningContains(const CalibrationRun& run, const std::string& text) {
  for (const std::string& w : run.warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

TEST(DegenerateTest, MarkerBehindTheCameraIsRefusedByName) {
  auto c = testing::Simulated(testing::Table1(), 8, 0);
  c->set.points[0].h_m = 2000e3;  // above the spacecraft (670 km): behind the camera
  std::string error;
  ASSERT_TRUE(BuildCalibrationData(c->set, &c->data, &error)) << error;
  CalibrationRun run;
  EXPECT_FALSE(RunCalibration(c->data, CalibrateOptions{}, &run, &error));
  EXPECT_NE(error.find("point '" + c->set.points[0].id + "'"), std::string::npos) << error;
  EXPECT_NE(error.find("behind"), std::string::npos) << error;
}

// A robust scale whose square underflows makes the Cauchy cost NaN: the solve fails in
// one line naming it, not later as a writer refusing the NaN of calibration.csv (the
// command refuses such a --robust_scale_px before any work; this is the library's own
// guard, for callers that build the options themselves).
TEST(DegenerateTest, ANonFiniteCostIsAFailedSolve) {
  auto c = testing::Simulated(testing::Table1(), 8, 0);
  CeresCalibrationOptions options;
  options.robust = RobustLoss::kCauchy;
  options.robust_scale_px = 1e-300;
  CalibrationResult result;
  std::string error;
  EXPECT_FALSE(SolveCeres(c->data, options, &result, &error));
  EXPECT_NE(error.find("expected a finite final cost, found "), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
}

TEST(DegenerateTest, ImageWithoutMarkersIsNamed) {
  auto c = testing::Simulated(testing::Table2(), 8, 0);
  Image extra = c->set.images[0];
  extra.id = "NO_MARKERS";
  c->set.images.push_back(extra);
  std::string error;
  ASSERT_TRUE(BuildCalibrationData(c->set, &c->data, &error)) << error;
  CalibrationRun run;
  ASSERT_TRUE(RunCalibration(c->data, CalibrateOptions{}, &run, &error)) << error;
  EXPECT_TRUE(AnyWarningContains(run, "1 image(s) without marker observations (NO_MARKERS)"));
}

TEST(DegenerateTest, TenDegreeAnglesAreRecoveredAndFlagged) {
  ScenarioOptions o = testing::NoiseFree(testing::Table2());
  o.theta_true_rad = Eigen::Vector3d(10.0, -4.0, 6.0) * kDegToRad;
  const auto c = testing::Simulated(o, 8, 0);
  CalibrateOptions options;
  options.solvers = {SolverKind::kCeres, SolverKind::kLinear};
  CalibrationRun run;
  std::string error;
  ASSERT_TRUE(RunCalibration(c->data, options, &run, &error)) << error;
  const Eigen::Vector3d err = testing::ErrorArcsec(run.results[0], *c);
  EXPECT_LT(err.cwiseAbs().maxCoeff(), 1e-3) << err.transpose();
  EXPECT_TRUE(AnyWarningContains(run, "beyond the small-angle regime"));
  // One linear step from zero is far off at 10 deg: the warning is not idle.
  EXPECT_GT(testing::ErrorArcsec(run.results[1], *c).cwiseAbs().maxCoeff(), 60.0);
}

}  // namespace
}  // namespace boresight
