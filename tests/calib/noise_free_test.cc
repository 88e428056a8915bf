// Noise-free image sets (every error source off, initial angles of 10 arcmin): full
// least squares and the iterated solution recover theta to 1e-4 arcsec; one linear step
// keeps the linearisation error; the fuzzy observer's error falls with passes.
#include <gtest/gtest.h>

#include "ba/calib/ceres_calibration.h"
#include "ba/calib/fuzzy_observer.h"
#include "ba/calib/reference_solvers.h"
#include "calib_test_util.h"

namespace boresight {
namespace {

using testing::ErrorArcsec;
using testing::NoiseFree;
using testing::Simulated;

class NoiseFreeTest : public ::testing::TestWithParam<int> {};

TEST_P(NoiseFreeTest, CeresAndIteratedRecoverTheTruth) {
  for (const ScenarioOptions& scenario : {testing::Table1(), testing::Table2()}) {
    const auto c = Simulated(NoiseFree(scenario), 7, GetParam());
    std::string error;
    CalibrationResult ceres_result, iterated, linear;
    ASSERT_TRUE(SolveCeres(c->data, CeresCalibrationOptions{}, &ceres_result, &error))
        << error;
    IteratedOptions it;
    it.iterations = 3;
    ASSERT_TRUE(SolveIterated(c->data, it, &iterated, &error)) << error;
    it.iterations = 1;
    ASSERT_TRUE(SolveIterated(c->data, it, &linear, &error)) << error;
    // 1e-4 arcsec = 5e-10 rad: far above the double-precision floor of the model
    // (~1e-12 rad over 670 km) and far below any physical error.
    EXPECT_LT(ErrorArcsec(ceres_result, *c).cwiseAbs().maxCoeff(), 1e-4)
        << ErrorArcsec(ceres_result, *c).transpose();
    EXPECT_LT(ErrorArcsec(iterated, *c).cwiseAbs().maxCoeff(), 1e-4)
        << ErrorArcsec(iterated, *c).transpose();
    // One step from theta = 0 leaves an error of second order in 10 arcmin: t3 enters
    // through e1, e2 ~ 1e-3 only, so its linearisation error is large (the paper's
    // "linearisation only" budget: 0.9", 0.7", 159"); it must be visible and bounded.
    const Eigen::Vector3d lin = ErrorArcsec(linear, *c).cwiseAbs();
    EXPECT_GT(lin.maxCoeff(), 1e-3) << lin.transpose();
    EXPECT_LT(lin.maxCoeff(), 3600.0) << lin.transpose();
    RecordProperty("linear_error_t3_arcsec", std::to_string(lin[2]));
  }
}

INSTANTIATE_TEST_SUITE_P(Runs, NoiseFreeTest, ::testing::Values(0, 1, 2));

TEST(NoiseFreeFuzzyTest, ErrorFallsWithPassesAndApproachesIterated) {
  const auto c = Simulated(NoiseFree(testing::Table1()), 11, 0);
  std::string error;
  double previous = 1e300;
  for (int passes : {1, 3, 12, 60, 600}) {
    FuzzyOptions options;
    options.passes = passes;
    CalibrationResult result;
    ASSERT_TRUE(SolveFuzzy(c->data, options, &result, &error)) << error;
    const double err = ErrorArcsec(result, *c).norm();
    EXPECT_LE(err, previous * (1.0 + 1e-9)) << passes;
    previous = err;
  }
  // With P carried over passes the data weight grows like N_L: 6000 passes leave a
  // residual pull of the 10 arcmin initial uncertainty of order r^2 / (N_L s0^2 e^2),
  // i.e. well below 0.01 arcsec here.
  FuzzyOptions many;
  many.passes = 6000;
  CalibrationResult result;
  ASSERT_TRUE(SolveFuzzy(c->data, many, &result, &error)) << error;
  EXPECT_LT(ErrorArcsec(result, *c).norm(), 0.05) << ErrorArcsec(result, *c).transpose();
}

}  // namespace
}  // namespace boresight
