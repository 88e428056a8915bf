// The star tracker's correlated error over a pass (FLIGHT-DATA.md attitude_noise.csv):
// Table 2's twelve exposures, a Gauss-Markov error of 2, 2, 10 arcsec with tau 60 s on
// top of the white 0.4, 0.4, 4 arcsec, every other error source as in Table 2. With
// exposures seconds apart they share most of their attitude error, so an estimator that
// treats them as independent divides an error it cannot average by sqrt(12): its
// reported sds are too small and its NEES far above 3. The joint prior
// (ba/calib/star_tracker_correlation.h) reports honest sds: over 500 runs the mean of
// e^T P^-1 e (theta, the reported covariance P) lies in the 99 % interval of
// chi2(1500) / 500 = [2.72, 3.29].
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ba/calib/ceres_calibration.h"
#include "ba/sim/paper_scenarios.h"
#include "ba/stats/chi_square.h"
#include "calib_test_util.h"

namespace boresight {
namespace {

using testing::Simulated;

ScenarioOptions CorrelatedStarTracker() {
  ScenarioOptions o = PaperTable2();
  o.pointing_error_m = 0.0;  // the telemetry mode tracks its aim point continuously
  o.marker_grid_n = 3;
  o.marker_grid_side_m = 5000.0;
  o.telemetry = true;
  o.gm_sigma_rad = Eigen::Vector3d(2.0, 2.0, 10.0) * kArcsecToRad;
  o.gm_tau_s = 60.0;
  return o;
}

// Mean NEES of theta over `runs` runs of the scenario, solved with or without the joint
// prior.
double MeanNees(int runs, bool correlate) {
  const ScenarioOptions o = CorrelatedStarTracker();
  CeresCalibrationOptions options;
  options.correlate_star_tracker = correlate;
  double sum = 0.0;
  for (int run = 0; run < runs; ++run) {
    const auto c = Simulated(o, 2027, run);
    CalibrationResult r;
    std::string error;
    EXPECT_TRUE(SolveCeres(c->data, options, &r, &error)) << error;
    if (r.cameras.empty() || !r.cameras[0].covariance_rad2) {
      ADD_FAILURE() << "run " << run << ": no covariance";
      return NAN;
    }
    EXPECT_TRUE(r.converged) << run << ": " << r.termination;
    const Eigen::Vector3d e = r.cameras[0].theta_rad - c->report.truth.theta_rad;
    sum += e.dot(r.cameras[0].covariance_rad2->ldlt().solve(e));
  }
  return sum / runs;
}

TEST(StarTrackerNeesTest, JointPriorIsHonestIndependentPriorsAreOverConfident) {
  constexpr int kRuns = 500;
  const double nees = MeanNees(kRuns, true);
  EXPECT_GT(nees, ChiSquareQuantile(0.005, 3.0 * kRuns) / kRuns);
  EXPECT_LT(nees, ChiSquareQuantile(0.995, 3.0 * kRuns) / kRuns);
  RecordProperty("nees_joint_mean", std::to_string(nees));
  // The naive estimator, 100 runs: far outside even the 99.9 % interval of chi2(300)/100
  // ([2.41, 3.70]); the factor is about the exposures the correlation makes one.
  constexpr int kNaiveRuns = 100;
  const double naive = MeanNees(kNaiveRuns, false);
  EXPECT_GT(naive, 2.0 * ChiSquareQuantile(0.9995, 3.0 * kNaiveRuns) / kNaiveRuns);
  RecordProperty("nees_independent_mean", std::to_string(naive));
}

}  // namespace
}  // namespace boresight
