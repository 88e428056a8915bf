// Gross outliers (mis-identified markers, the paper's reference [10]): with ~10 % of the
// observations displaced by 50 px, Ceres with a Cauchy loss and iterative rejection stays
// within 2x the clean Cramer-Rao bound; plain least squares is dragged far off, and its
// own statistics say so (sigma0 >> 1, chi-square p ~ 0): why the options exist.
#include <gtest/gtest.h>

#include <cmath>

#include "ba/calib/ceres_calibration.h"
#include "ba/experiment/cramer_rao.h"
#include "calib_test_util.h"

namespace boresight {
namespace {

constexpr int kRuns = 30;

ScenarioOptions Scenario(double outlier_fraction) {
  ScenarioOptions o = testing::Table2();
  o.n_markers = 5;  // 60 observations, ~6 of them outliers
  o.outlier_fraction = outlier_fraction;
  o.outlier_px = 50.0;
  return o;
}

TEST(OutlierTest, RobustRejectionStaysNearTheCleanBoundPlainLeastSquaresDoesNot) {
  Eigen::Vector3d sum2_robust = Eigen::Vector3d::Zero(), sum2_plain = Eigen::Vector3d::Zero(),
                  sum_bound = Eigen::Vector3d::Zero();
  int outliers = 0, rejected = 0, flagged_plain = 0;
  for (int run = 0; run < kRuns; ++run) {
    const auto dirty = testing::Simulated(Scenario(0.1), 404, run);
    const auto clean = testing::Simulated(Scenario(0.0), 404, run);  // same geometry
    std::string error;
    std::vector<Eigen::Matrix3d> bound;
    ASSERT_TRUE(CramerRaoTheta(clean->data, CeresCalibrationOptions{},
                               TruthOfSimulation(clean->data, clean->report.truth), &bound,
                               &error))
        << error;
    sum_bound += bound[0].diagonal();
    CeresCalibrationOptions robust;
    robust.robust = RobustLoss::kCauchy;
    robust.robust_scale_px = 1.0;
    robust.reject_sigma = 5.0;
    CalibrationResult r, plain;
    ASSERT_TRUE(SolveCeres(dirty->data, robust, &r, &error)) << error;
    ASSERT_TRUE(SolveCeres(dirty->data, CeresCalibrationOptions{}, &plain, &error)) << error;
    sum2_robust += testing::ErrorArcsec(r, *dirty).cwiseAbs2();
    sum2_plain += testing::ErrorArcsec(plain, *dirty).cwiseAbs2();
    outliers += static_cast<int>(dirty->report.truth.outlier_observations.size());
    rejected += r.rejected_observations;
    if (plain.sigma0 && *plain.sigma0 > 10.0 && *plain.chi2_p_value < 1e-6) ++flagged_plain;
  }
  const Eigen::Vector3d bound_sd = (sum_bound / kRuns).cwiseSqrt() * kRadToArcsec;
  const Eigen::Vector3d robust_rms = (sum2_robust / kRuns).cwiseSqrt();
  const Eigen::Vector3d plain_rms = (sum2_plain / kRuns).cwiseSqrt();
  // 2x: the bound. A 30-run RMS has ~13 % sampling error, so an efficient
  // estimator (ratio ~1) fails this only if rejection or the loss truly break.
  for (int i = 0; i < 3; ++i)
    EXPECT_LT(robust_rms[i], 2.0 * bound_sd[i])
        << "axis " << i + 1 << ": robust " << robust_rms[i] << "\" bound " << bound_sd[i];
  // Without robust handling at least one axis is far off the bound...
  EXPECT_GT((plain_rms.array() / bound_sd.array()).maxCoeff(), 5.0) << plain_rms.transpose();
  // ...and every such solve says its data do not fit its sigmas.
  EXPECT_EQ(flagged_plain, kRuns);
  // Rejection finds the outliers (a displaced point can also leave the sensor, so the
  // simulator's count is an upper bound of what is observed).
  EXPECT_GT(outliers, kRuns * 3);
  EXPECT_GE(rejected, outliers * 8 / 10) << rejected << " of " << outliers;
  EXPECT_LE(rejected, outliers + kRuns) << rejected << " of " << outliers;
  RecordProperty("robust_over_bound_t3", std::to_string(robust_rms[2] / bound_sd[2]));
  RecordProperty("plain_over_bound_t3", std::to_string(plain_rms[2] / bound_sd[2]));
}

}  // namespace
}  // namespace boresight
