// The bound of the joint adjustment (ba/experiment/cramer_rao_adjustment.h) against two
// independent things: (1) on a noise-free set the adjustment's solution is the truth,
// so its own reported covariance there must equal the bound; (2) over 200 runs with
// every error source on, the scatter of the adjustment's theta and objects about the
// truth must fit the bound: the NEES sum e^T P_bound^-1 e over the runs is chi-square
// with 3 x 200 degrees of freedom when the estimator is efficient.
#include "ba/experiment/cramer_rao_adjustment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "ba/georef/adjust.h"
#include "ba/stats/chi_square.h"
#include "tests/georef/georef_test_util.h"

namespace boresight::testing {
namespace {

double RelativeDifference(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return (a - b).norm() / b.norm();
}

// The adjustment of a simulated set (default options) and its bound at that set's truth.
void AdjustAndBound(const GeorefCase& c, AdjustResult* r, AdjustmentBound* bound) {
  const AdjustOptions options;
  std::string error;
  ASSERT_TRUE(RunAdjustment(c.set, options, r, &error)) << error;
  ASSERT_TRUE(CramerRaoAdjustment(c.set, options,
                                  GeorefTruthOfSimulation(c.context, c.report.truth), bound,
                                  &error))
      << error;
}

TEST(CramerRaoAdjustmentTest, IsTheAdjustmentsOwnCovarianceAtTheTruth) {
  ScenarioOptions o = NoiseFree(JointScenario());
  o.focal_error = false;  // else the focal prior (mean 0) pulls the solution off the truth
  const auto c = SimulateGeoref(o, 31, 0);
  AdjustResult r;
  AdjustmentBound bound;
  ASSERT_NO_FATAL_FAILURE(AdjustAndBound(*c, &r, &bound));
  ASSERT_EQ(bound.cameras.size(), 1u);
  ASSERT_TRUE(r.calibration.cameras[0].covariance_rad2.has_value());
  // The solution sits within ~1 mm and 1e-3" of the truth (adjust_test.cc), where the
  // Jacobian changes by ~1e-9 relative: measured 1.0e-8 at most; 1e-7 leaves room for
  // the solver's stopping point.
  double worst = RelativeDifference(*r.calibration.cameras[0].covariance_rad2,
                                    bound.cameras[0].theta_covariance_rad2);
  EXPECT_LT(worst, 1e-7);
  int objects = 0;
  for (const LocatedPoint& p : r.points) {
    if (c->set.points[p.point].role != PointRole::kObject) continue;
    ++objects;
    ASSERT_TRUE(p.covariance_m2 && bound.point_covariance_m2[p.point]);
    const double d = RelativeDifference(*p.covariance_m2, *bound.point_covariance_m2[p.point]);
    EXPECT_LT(d, 1e-7) << c->set.points[p.point].id;
    worst = std::max(worst, d);
  }
  EXPECT_EQ(objects, 16);
  std::cout << "largest relative difference, adjustment covariance vs bound: " << worst
            << "\n";
}

TEST(CramerRaoAdjustmentTest, ScatterOfTheAdjustmentFitsTheBoundOverRuns) {
  constexpr int kRuns = 200;
  const std::vector<int> objects = {0, 3, 5, 15};  // centre and corners of the grid
  std::vector<double> nees(objects.size() + 1, 0.0);
  for (int run = 0; run < kRuns; ++run) {
    const auto c = SimulateGeoref(JointScenario(), 32, run);
    AdjustResult r;
    AdjustmentBound bound;
    ASSERT_NO_FATAL_FAILURE(AdjustAndBound(*c, &r, &bound));
    const Eigen::Vector3d et = r.calibration.cameras[0].theta_rad - c->report.truth.theta_rad;
    nees[0] += et.dot(bound.cameras[0].theta_covariance_rad2.ldlt().solve(et));
    std::vector<int> object_points;
    for (size_t k = 0; k < c->set.points.size(); ++k)
      if (c->set.points[k].role == PointRole::kObject) object_points.push_back(k);
    ASSERT_EQ(object_points.size(), 16u);
    for (size_t i = 0; i < objects.size(); ++i) {
      const int k = object_points[objects[i]];
      ASSERT_TRUE(bound.point_covariance_m2[k].has_value());
      const Eigen::Vector3d e = r.points[k].position_m - c->report.truth.point_position_j[k];
      nees[i + 1] += e.dot(bound.point_covariance_m2[k]->ldlt().solve(e));
    }
  }
  // 99.9 % interval of chi-square(600): a correct bound fails one of the five sums with
  // probability ~0.5 %; the seed is fixed, so the outcome is too.
  const double dof = 3.0 * kRuns;
  const double lo = ChiSquareQuantile(0.0005, dof), hi = ChiSquareQuantile(0.9995, dof);
  for (size_t i = 0; i < nees.size(); ++i) {
    std::cout << (i == 0 ? "theta" : "object") << " NEES sum against the bound " << nees[i]
              << " (" << dof << " dof, 99.9 % interval [" << lo << ", " << hi << "])\n";
    EXPECT_GT(nees[i], lo) << i;
    EXPECT_LT(nees[i], hi) << i;
  }
}

}  // namespace
}  // namespace boresight::testing
