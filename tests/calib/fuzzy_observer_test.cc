// The fuzzy observer (a reconstruction, see ba/calib/fuzzy_observer.h): with many passes
// the kalman gain approaches the least-squares estimate of the same noisy equations;
// both loop orders agree; the projection gain corrects t1, t2 but barely moves t3.
#include <gtest/gtest.h>

#include "ba/calib/fuzzy_observer.h"
#include "ba/calib/reference_solvers.h"
#include "calib_test_util.h"

namespace boresight {
namespace {

// theta of the fuzzy observer minus that of least squares on the same equations, arcsec.
double GapToLeastSquares(const CalibrationData& data, const FuzzyOptions& options) {
  std::string error;
  IteratedOptions it;
  it.iterations = 20;
  CalibrationResult ls, fuzzy;
  EXPECT_TRUE(SolveIterated(data, it, &ls, &error));
  EXPECT_TRUE(SolveFuzzy(data, options, &fuzzy, &error));
  return (fuzzy.cameras[0].theta_rad - ls.cameras[0].theta_rad).norm() * kRadToArcsec;
}

TEST(FuzzyObserverTest, SweepOrderConvergesToLeastSquaresOnNoisyData) {
  // Sweeping all images N_L times with P carried over weighs the data N_L times against
  // the prior: the gap to least squares falls like 1 / N_L (measured: 0.6", 0.06",
  // 0.006", 0.0006" for 12 ... 12000 passes on seed 17 run 0).
  const auto c = testing::Simulated(testing::Table1(), 17, 0);
  double previous = 1e300;
  for (int passes : {12, 120, 1200, 12000}) {
    FuzzyOptions options;
    options.loop_order = FuzzyLoopOrder::kSweep;
    options.passes = passes;
    const double gap = GapToLeastSquares(c->data, options);
    EXPECT_LT(gap, 0.5 * previous) << passes;
    previous = gap;
    RecordProperty("sweep_gap_arcsec_" + std::to_string(passes), std::to_string(gap));
  }
  EXPECT_LT(previous, 0.005);
}

TEST(FuzzyObserverTest, ImageOrderStopsAtItsOwnFixedPoint) {
  // Image by image (the paper's reading), each image's equations are re-linearised only
  // while that image is processed, so the observer settles at a point of its own: on
  // these runs 0.05"-0.12" from least squares in t3 however many passes. Reported, not
  // tuned away; bounded here so a regression that breaks convergence shows.
  for (int run = 0; run < 3; ++run) {
    const auto c = testing::Simulated(testing::Table1(), 17, run);
    FuzzyOptions options;
    options.passes = 12000;
    const double gap = GapToLeastSquares(c->data, options);
    EXPECT_LT(gap, 0.5) << run;
    RecordProperty("image_gap_arcsec_" + std::to_string(run), std::to_string(gap));
  }
}

TEST(FuzzyObserverTest, LoopOrdersAgreeClosely) {
  const auto c = testing::Simulated(testing::Table1(), 17, 1);
  std::string error;
  FuzzyOptions image, sweep;
  image.passes = sweep.passes = 60;
  sweep.loop_order = FuzzyLoopOrder::kSweep;
  CalibrationResult a, b;
  ASSERT_TRUE(SolveFuzzy(c->data, image, &a, &error));
  ASSERT_TRUE(SolveFuzzy(c->data, sweep, &b, &error));
  const Eigen::Vector3d diff = (a.cameras[0].theta_rad - b.cameras[0].theta_rad) * kRadToArcsec;
  EXPECT_LT(diff.head<2>().cwiseAbs().maxCoeff(), 0.1) << diff.transpose();
  EXPECT_LT(std::abs(diff[2]), 10.0) << diff.transpose();
}

TEST(FuzzyObserverTest, ProjectionGainBarelyMovesT3) {
  const auto c = testing::Simulated(testing::NoiseFree(testing::Table1()), 17, 2);
  std::string error;
  FuzzyOptions options;
  options.gain = FuzzyGain::kProjection;
  options.passes = 60;
  CalibrationResult result;
  ASSERT_TRUE(SolveFuzzy(c->data, options, &result, &error));
  const Eigen::Vector3d err = testing::ErrorArcsec(result, *c);
  const Eigen::Vector3d truth = c->report.truth.theta_rad * kRadToArcsec;
  // t1, t2 corrected to within 1 % of their initial error (what remains is t3's error
  // seen through the off-centre markers).
  EXPECT_LT(err.head<2>().cwiseAbs().maxCoeff(), 0.01 * truth.head<2>().norm())
      << err.transpose();
  // t3 keeps most of its initial error (it is corrected only through e1, e2 ~ 1e-3).
  EXPECT_GT(std::abs(err[2]), 0.5 * std::abs(truth[2])) << err.transpose();
}

}  // namespace
}  // namespace boresight
