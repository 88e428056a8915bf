// Interior orientation estimated with the boresight (issue 13) on the calibration-field
// scenario (ba/sim/calibration_field.h): a noise-free wide field recovers the principal
// point, the distortion and theta; a narrow field names the principal point against the
// rotation instead of printing a number for them; a combination neither the data nor the
// priors fix is refused; and over a Monte-Carlo series with the truth drawn from the
// priors, the reported sds are honest (NEES) and the errors reach the Cramer-Rao bound.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "ba/calib/calibrate.h"
#include "ba/calib/ceres_calibration.h"
#include "ba/experiment/cramer_rao.h"
#include "ba/sim/calibration_field.h"
#include "ba/stats/chi_square.h"
#include "calib_test_util.h"

namespace boresight {
namespace {

using testing::ErrorArcsec;
using testing::NoiseFree;
using testing::Simulated;

bool Contains(const std::vector<std::string>& lines, const std::string& text) {
  for (const std::string& l : lines)
    if (l.find(text) != std::string::npos) return true;
  return false;
}

TEST(InteriorTest, NoiseFreeWideFieldRecoversPrincipalPointDistortionAndTheta) {
  ScenarioOptions o = NoiseFree(CalibrationFieldScenario(FieldCamera::kWide));
  // Priors far looser than what the field determines, so that their pull on the
  // estimate (posterior variance / prior variance, below 1e-5 here) stays under the
  // tolerances; the truth is off the model by a set amount in every parameter.
  o.sigma_interior << 100.0, 100.0, 1.0, 1.0, 0.0, 0.1, 0.1;
  Eigen::Matrix<double, 7, 1> error_true = Eigen::Matrix<double, 7, 1>::Zero();
  error_true << 0.7, -0.4, 0.01, 0.002, 0.0, 1e-4, -5e-5;
  o.interior_error_true = error_true;
  const auto c = Simulated(o, 21, 0);
  CalibrationResult r;
  std::string error;
  ASSERT_TRUE(SolveCeres(c->data, CeresCalibrationOptions{}, &r, &error)) << error;
  ASSERT_TRUE(r.converged) << r.termination;
  const CameraCalibration& cal = r.cameras.at(0);
  ASSERT_TRUE(cal.interior.has_value());
  const Eigen::Matrix<double, 7, 1> est = InteriorValues(*cal.interior);
  const Eigen::Matrix<double, 7, 1> truth = InteriorValues(c->report.truth.interior);
  EXPECT_LT(std::fabs(est[0] - truth[0]), 1e-4) << est[0] - truth[0];
  EXPECT_LT(std::fabs(est[1] - truth[1]), 1e-4) << est[1] - truth[1];
  EXPECT_LT(std::fabs(est[2] - truth[2]), 1e-6 * std::fabs(truth[2])) << est[2] - truth[2];
  EXPECT_LT(ErrorArcsec(r, *c).cwiseAbs().maxCoeff(), 1e-4) << ErrorArcsec(r, *c).transpose();
  // k3 has no prior: held at camera.csv's value, exactly.
  EXPECT_EQ(est[4], c->set.cameras[0].distortion.k3);
  EXPECT_FALSE(cal.interior_estimated[4]);
  ASSERT_TRUE(cal.interior_covariance.has_value());
  EXPECT_EQ((*cal.interior_covariance)(4, 4), 0.0);
}

TEST(InteriorTest, NarrowFieldNamesThePrincipalPointAgainstTheRotation) {
  const auto c = Simulated(CalibrationFieldScenario(FieldCamera::kNarrow), 5, 0);
  CalibrationRun run;
  std::string error;
  ASSERT_TRUE(RunCalibration(c->data, CalibrateOptions{}, &run, &error)) << error;
  ASSERT_EQ(run.interior_correlations.size(), 1u);
  const CameraCorrelation& cc = run.interior_correlations[0];
  // Names t1 t2 t3 df cx cy k1: cx is column 4, t2 column 1.
  ASSERT_EQ(cc.names.size(), 7u);
  EXPECT_EQ(cc.names[1], "t2");
  EXPECT_EQ(cc.names[4], "cx");
  EXPECT_GT(std::fabs(cc.correlation(1, 4)), 0.999);
  EXPECT_TRUE(Contains(run.warnings, "t2 and cx correlate at")) << run.warnings.size();
  EXPECT_TRUE(Contains(run.warnings, "t1 and cy correlate at"));
  EXPECT_TRUE(Contains(run.warnings, "cx rests on its prior"));
  EXPECT_TRUE(Contains(run.warnings, "hold cx only if it is known better than its prior"));
  // The prior carries cx: its sd is the prior's, and theta's sd follows it (one pixel is
  // 0.92 arcsec for this camera), instead of an angle reported to 0.01 arcsec.
  const CameraCalibration& cal = run.results.at(0).cameras.at(0);
  ASSERT_TRUE(cal.interior_covariance && cal.covariance_rad2);
  EXPECT_NEAR(std::sqrt((*cal.interior_covariance)(0, 0)), 2.0, 0.05);
  EXPECT_GT(std::sqrt((*cal.covariance_rad2)(1, 1)) * kRadToArcsec, 1.5);
  // Holding cx and cy removes the finding and gives the angles their data-only sd (an
  // sd that leaves out the principal point's real error: hence the advice's "only if").
  CalibrateOptions held;
  ASSERT_TRUE(ParseInteriorSelection("k1", &held.ceres.estimate_interior, &error));
  CalibrationRun without;
  ASSERT_TRUE(RunCalibration(c->data, held, &without, &error)) << error;
  EXPECT_FALSE(Contains(without.warnings, "correlate at"));
  EXPECT_LT(std::sqrt((*without.results.at(0).cameras.at(0).covariance_rad2)(1, 1)) *
                kRadToArcsec,
            0.5);
}

TEST(InteriorTest, RefusesACombinationNeitherTheDataNorThePriorsDetermine) {
  // The paper's Table 1 (two markers, two images: 8 pixel equations) cannot determine
  // three angles, the focal length and seven interior parameters, and priors of 1e8
  // say nothing.
  const auto c = Simulated(NoiseFree(testing::Table1()), 3, 0);
  Camera& camera = c->set.cameras[0];
  camera.sigma_cx_px = camera.sigma_cy_px = 1e8;
  camera.sigma_k1 = camera.sigma_k2 = camera.sigma_k3 = camera.sigma_p1 = camera.sigma_p2 =
      1e8;
  CalibrationRun run;
  std::string error;
  EXPECT_FALSE(RunCalibration(c->data, CalibrateOptions{}, &run, &error));
  EXPECT_NE(error.find("is determined by neither the data nor the priors"), std::string::npos)
      << error;
  EXPECT_NE(error.find("cx"), std::string::npos) << error;
}

TEST(InteriorTest, RefusesAnAngleThePrincipalPointTakesAway) {
  // A wide prior (1000 px) on cx: the data of Table 1 then leave t2 at an sd of about
  // 900 arcsec, beyond the observability limit: refused, with the pair and the combination
  // the data do fix named, and no angle printed.
  const auto c = Simulated(testing::Table1(), 3, 0);
  c->set.cameras[0].sigma_cx_px = 1000.0;
  CalibrateOptions options;
  options.observability.max_sd_rad = 600.0 * kArcsecToRad;  // calibrate's default
  CalibrationRun run;
  std::string error;
  EXPECT_FALSE(RunCalibration(c->data, options, &run, &error));
  EXPECT_NE(error.find("t2 is not determined with cx estimated"), std::string::npos) << error;
  EXPECT_NE(error.find("the data fix t2 - 0.924 cx only"), std::string::npos) << error;
  EXPECT_NE(error.find("hold cx"), std::string::npos) << error;
  EXPECT_TRUE(run.results.empty());
}

// Monte Carlo on the wide calibration field, the truth drawn from the priors (so the
// bound with priors is the one the estimator can reach). Per parameter, the sample
// variance of the errors over the bound's variance is chi2(n)/n when the estimator is
// efficient; per run, e^T P^-1 e of theta and of the estimated interior parameters with
// the REPORTED covariance P is chi2(3) and chi2(6). Both are checked in their 99.9 %
// intervals (n = 120: the variance ratio lies in [0.66, 1.44]); the documented series
// of 1000 runs is docs/interior.md's.
TEST(InteriorTest, MonteCarloErrorsReachTheBoundAndTheReportedSdsAreHonest) {
  constexpr int kRuns = 120;
  ScenarioOptions o = CalibrationFieldScenario(FieldCamera::kWide);
  o.marker_grid_n = 8;  // 64 markers: the dense covariances of a run take 1/8 the time
  const std::vector<int> free_interior = {0, 1, 2, 3, 5, 6};  // k3 has no prior
  std::vector<double> sum_sq(3 + 7, 0.0), sum_bound(3 + 7, 0.0);
  double nees_theta = 0.0, nees_interior = 0.0;
  std::string error;
  for (int run = 0; run < kRuns; ++run) {
    const auto c = Simulated(o, 77, run);
    CalibrationResult r;
    ASSERT_TRUE(SolveCeres(c->data, CeresCalibrationOptions{}, &r, &error)) << error;
    ASSERT_TRUE(r.converged) << run << ": " << r.termination;
    const CameraCalibration& cal = r.cameras.at(0);
    ASSERT_TRUE(cal.covariance_rad2 && cal.interior_covariance) << run;
    const Eigen::Vector3d e_theta = cal.theta_rad - c->report.truth.theta_rad;
    const Eigen::Matrix<double, 7, 1> e_int =
        InteriorValues(*cal.interior) - InteriorValues(c->report.truth.interior);
    std::vector<Eigen::Matrix3d> bound_theta;
    std::vector<Eigen::Matrix<double, 7, 7>> bound_int;
    const CalibrationTruth truth = TruthOfSimulation(c->data, c->report.truth);
    ASSERT_TRUE(CramerRaoTheta(c->data, CeresCalibrationOptions{}, truth, &bound_theta, &error))
        << error;
    ASSERT_TRUE(
        CramerRaoInterior(c->data, CeresCalibrationOptions{}, truth, &bound_int, &error))
        << error;
    for (int i = 0; i < 3; ++i) {
      sum_sq[i] += e_theta[i] * e_theta[i];
      sum_bound[i] += bound_theta[0](i, i);
    }
    for (int j : free_interior) {
      sum_sq[3 + j] += e_int[j] * e_int[j];
      sum_bound[3 + j] += bound_int[0](j, j);
    }
    nees_theta += e_theta.dot(cal.covariance_rad2->inverse() * e_theta);
    Eigen::VectorXd e(free_interior.size());
    Eigen::MatrixXd p(free_interior.size(), free_interior.size());
    for (size_t a = 0; a < free_interior.size(); ++a) {
      e[a] = e_int[free_interior[a]];
      for (size_t b = 0; b < free_interior.size(); ++b)
        p(a, b) = (*cal.interior_covariance)(free_interior[a], free_interior[b]);
    }
    nees_interior += e.dot(p.ldlt().solve(e));
  }
  const double lo = ChiSquareQuantile(0.0005, kRuns) / kRuns;
  const double hi = ChiSquareQuantile(0.9995, kRuns) / kRuns;
  const char* names[10] = {"t1", "t2", "t3", "cx", "cy", "k1", "k2", "k3", "p1", "p2"};
  for (int k = 0; k < 10; ++k) {
    if (k == 3 + 4) continue;  // k3 held
    const double ratio = sum_sq[k] / sum_bound[k];
    EXPECT_GT(ratio, lo) << names[k];
    EXPECT_LT(ratio, hi) << names[k];
    RecordProperty(std::string("variance_over_bound_") + names[k], std::to_string(ratio));
  }
  EXPECT_GT(nees_theta, ChiSquareQuantile(0.0005, 3.0 * kRuns));
  EXPECT_LT(nees_theta, ChiSquareQuantile(0.9995, 3.0 * kRuns));
  EXPECT_GT(nees_interior, ChiSquareQuantile(0.0005, 6.0 * kRuns));
  EXPECT_LT(nees_interior, ChiSquareQuantile(0.9995, 6.0 * kRuns));
  RecordProperty("nees_theta_mean", std::to_string(nees_theta / kRuns));
  RecordProperty("nees_interior_mean", std::to_string(nees_interior / kRuns));
}

}  // namespace
}  // namespace boresight
