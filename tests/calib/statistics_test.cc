// Seeded Monte-Carlo checks of the calibration's statistics (200 runs each):
// - star tracker as the only error: the scatter of theta is sigma_st / sqrt(images),
//   the paper's sanity anchor (0.4/sqrt2 = 0.28", 4/sqrt2 = 2.8");
// - honest covariance: Ceres' reported sd of each angle is within 15 % of the scatter.
// Tolerances come from the chi-square distribution of a sample variance.
#include <gtest/gtest.h>

#include <cmath>

#include "ba/calib/ceres_calibration.h"
#include "ba/calib/reference_solvers.h"
#include "ba/stats/chi_square.h"
#include "calib_test_util.h"

namespace boresight {
namespace {

constexpr int kRuns = 200;

// (n - 1) s^2 / sigma^2 ~ chi2(n - 1): the two-sided 99.9 % interval of s / sigma.
void SampleSdInterval(int n, double* lo, double* hi) {
  *lo = std::sqrt(ChiSquareQuantile(0.0005, n - 1) / (n - 1));
  *hi = std::sqrt(ChiSquareQuantile(0.9995, n - 1) / (n - 1));
}

// Star tracker as the only error source. Two estimators must give sigma_st / sqrt(2):
// Ceres modelling each image's attitude error with its prior (markers held: they are
// exact here), and the paper's least squares when the markers sit symmetrically about
// the image centre (no pointing error). With a pointing error the paper's least squares
// turns the per-image attitude errors into t3 through the off-centre markers' lever
// arm (MODEL.md section 6): that case is shown, not hidden, by the last check.
TEST(StatisticsTest, StarTrackerOnlyGivesSigmaOverSqrtImages) {
  ScenarioOptions o = testing::NoiseFree(testing::Table1());
  o.star_tracker_error = true;
  ScenarioOptions centred = o;
  centred.pointing_error_m = 0.0;
  CeresCalibrationOptions ceres_options;
  ceres_options.estimate_points = false;
  IteratedOptions it;
  it.iterations = 12;
  Eigen::Vector3d sum2_ceres = Eigen::Vector3d::Zero(), sum2_iter = Eigen::Vector3d::Zero(),
                  sum2_offset = Eigen::Vector3d::Zero();
  for (int run = 0; run < kRuns; ++run) {
    std::string error;
    const auto c = testing::Simulated(o, 2021, run);
    CalibrationResult ceres_result, offset;
    ASSERT_TRUE(SolveCeres(c->data, ceres_options, &ceres_result, &error)) << error;
    ASSERT_TRUE(SolveIterated(c->data, it, &offset, &error)) << error;
    sum2_ceres += testing::ErrorArcsec(ceres_result, *c).cwiseAbs2();
    sum2_offset += testing::ErrorArcsec(offset, *c).cwiseAbs2();
    const auto d = testing::Simulated(centred, 2021, run);
    CalibrationResult iterated;
    ASSERT_TRUE(SolveIterated(d->data, it, &iterated, &error)) << error;
    sum2_iter += testing::ErrorArcsec(iterated, *d).cwiseAbs2();
  }
  // The errors have mean zero by construction, so the RMS about zero is a sample sd
  // with n degrees of freedom.
  const Eigen::Vector3d expected = o.sigma_st_rad * kRadToArcsec / std::sqrt(2.0);
  const Eigen::Vector3d sd_ceres = (sum2_ceres / kRuns).cwiseSqrt();
  const Eigen::Vector3d sd_iter = (sum2_iter / kRuns).cwiseSqrt();
  const Eigen::Vector3d sd_offset = (sum2_offset / kRuns).cwiseSqrt();
  double lo, hi;
  SampleSdInterval(kRuns + 1, &lo, &hi);
  for (int i = 0; i < 3; ++i) {
    EXPECT_GT(sd_ceres[i], lo * expected[i]) << "ceres axis " << i + 1;
    EXPECT_LT(sd_ceres[i], hi * expected[i]) << "ceres axis " << i + 1;
    EXPECT_GT(sd_iter[i], lo * expected[i]) << "iterated axis " << i + 1;
    EXPECT_LT(sd_iter[i], hi * expected[i]) << "iterated axis " << i + 1;
  }
  // Off-centre markers: t1, t2 unaffected, t3 several times worse than sigma / sqrt(2).
  EXPECT_LT(sd_offset[0], hi * expected[0]);
  EXPECT_GT(sd_offset[2], 3.0 * expected[2]) << sd_offset.transpose();
  RecordProperty("sd_arcsec", std::to_string(sd_ceres[2]) + " " + std::to_string(sd_iter[2]) +
                                  " " + std::to_string(sd_offset[2]));
}

void ExpectHonestCovariance(const ScenarioOptions& scenario, uint64_t seed) {
  Eigen::Vector3d sum2_err = Eigen::Vector3d::Zero(), sum_var = Eigen::Vector3d::Zero();
  for (int run = 0; run < kRuns; ++run) {
    const auto c = testing::Simulated(scenario, seed, run);
    std::string error;
    CalibrationResult result;
    ASSERT_TRUE(SolveCeres(c->data, CeresCalibrationOptions{}, &result, &error)) << error;
    ASSERT_TRUE(result.cameras[0].covariance_rad2.has_value());
    sum2_err += testing::ErrorArcsec(result, *c).cwiseAbs2();
    sum_var += result.cameras[0].covariance_rad2->diagonal() * kRadToArcsec * kRadToArcsec;
  }
  const Eigen::Vector3d scatter = (sum2_err / kRuns).cwiseSqrt();
  const Eigen::Vector3d reported = (sum_var / kRuns).cwiseSqrt();
  // 15 %: three standard errors of a 200-run sample sd (1 / sqrt(2 n) = 5 %).
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(reported[i] / scatter[i], 1.0, 0.15)
        << "axis " << i + 1 << ": reported " << reported[i] << "\" scatter " << scatter[i];
  }
}

TEST(StatisticsTest, CeresCovarianceIsHonestTable1) {
  ExpectHonestCovariance(testing::Table1(), 101);
}

TEST(StatisticsTest, CeresCovarianceIsHonestTable2) {
  ExpectHonestCovariance(testing::Table2(), 202);
}

}  // namespace
}  // namespace boresight
