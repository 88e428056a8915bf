// The joint adjustment on a Table 1 set with a 4 x 4 object grid: noise-free recovery of
// theta and objects, check points that change nothing, the two-step comparison, and the
// honesty of the Schur-complement covariances of theta and the objects over 200 runs.
#include "ba/georef/adjust.h"
#include "ba/georef/two_step.h"

#include <gtest/gtest.h>

#include <iostream>

#include "ba/stats/chi_square.h"

#include "tests/georef/georef_test_util.h"

namespace boresight::testing {
namespace {

TEST(AdjustTest, NoiseFreeRecoversThetaAndObjectsWithinOneMillimetre) {
  ScenarioOptions o = NoiseFree(JointScenario());
  o.focal_error = false;
  o.marker_error = false;
  const auto c = SimulateGeoref(o, 21, 0);
  AdjustOptions options;
  AdjustResult r;
  std::string error;
  ASSERT_TRUE(RunAdjustment(c->set, options, &r, &error)) << error;
  ASSERT_EQ(r.calibration.cameras.size(), 1u);
  EXPECT_LT((r.calibration.cameras[0].theta_rad - c->report.truth.theta_rad).norm() *
                kRadToArcsec,
            1e-3);
  int objects = 0;
  for (const LocatedPoint& p : r.points) {
    if (c->set.points[p.point].role != PointRole::kObject) continue;
    ++objects;
    ASSERT_TRUE(p.located);
    EXPECT_LT((p.position_m - c->report.truth.point_position_j[p.point]).norm(), 1e-3)
        << c->set.points[p.point].id;
    EXPECT_TRUE(p.covariance_m2.has_value());
  }
  EXPECT_EQ(objects, 16);
  EXPECT_EQ(r.linear_solver, "DENSE_SCHUR");
  const TwoStepComparison two_step = RunTwoStep(c->set, options.height);
  EXPECT_TRUE(two_step.done) << two_step.error;
}

TEST(AdjustTest, CheckPointsNeverEnterAndTheirErrorsAreReported) {
  ScenarioOptions o = JointScenario();
  o.check_points = {{300.0, -200.0, 0.0}, {-500.0, 400.0, 0.0}};
  const auto c = SimulateGeoref(o, 22, 0);
  AdjustOptions options;
  AdjustResult with;
  std::string error;
  ASSERT_TRUE(RunAdjustment(c->set, options, &with, &error)) << error;
  EXPECT_EQ(with.checks.n, 2);
  int reported = 0;
  for (const LocatedPoint& p : with.points) reported += p.check_error_enu_m.has_value();
  EXPECT_EQ(reported, 2);

  ImageSet reduced = c->set;
  std::vector<Point> points;
  for (const Point& p : reduced.points)
    if (p.role != PointRole::kCheck) points.push_back(p);
  reduced.points = points;
  std::vector<Observation> obs;
  for (Observation x : reduced.observations) {
    x.point = reduced.PointIndex(x.point_id);
    if (x.point >= 0) obs.push_back(x);
  }
  reduced.observations = obs;
  AdjustResult without;
  ASSERT_TRUE(RunAdjustment(reduced, options, &without, &error)) << error;
  // Bit for bit: every block lives in one buffer in set order, so the check points'
  // unused slots do not change the order Ceres eliminates and sums in.
  EXPECT_EQ(with.calibration.cameras[0].theta_rad, without.calibration.cameras[0].theta_rad);
  EXPECT_EQ(with.calibration.final_cost, without.calibration.final_cost);
  double worst = 0.0;
  for (const LocatedPoint& q : without.points) {
    if (!q.located) continue;
    const int k = c->set.PointIndex(reduced.points[q.point].id);
    worst = std::max(worst, (with.points[k].position_m - q.position_m).norm());
  }
  EXPECT_EQ(worst, 0.0);
  std::cout << "adjust with and without check points: largest point difference " << worst
            << " m\n";
}

// NEES e^T C^-1 e of theta and of four objects (corners and an inner one of the grid),
// each summed over 200 independent runs: chi-square with 600 degrees of freedom when
// the covariance is honest.
std::vector<double> NeesSums(bool estimate_focal, int runs) {
  const ScenarioOptions o = JointScenario();  // focal error 0.25 %, like the paper
  const std::vector<int> objects = {0, 3, 5, 15};  // of the 16, in set order
  std::vector<double> nees(objects.size() + 1, 0.0);
  for (int run = 0; run < runs; ++run) {
    const auto c = SimulateGeoref(o, 23, run);
    AdjustOptions options;
      options.estimate_focal = estimate_focal;
    AdjustResult r;
    std::string error;
    EXPECT_TRUE(RunAdjustment(c->set, options, &r, &error)) << error;
    if (!r.calibration.cameras.at(0).covariance_rad2) return {};
    const Eigen::Vector3d et =
        r.calibration.cameras[0].theta_rad - c->report.truth.theta_rad;
    nees[0] += et.dot(r.calibration.cameras[0].covariance_rad2->ldlt().solve(et));
    std::vector<const LocatedPoint*> located;
    for (const LocatedPoint& p : r.points)
      if (c->set.points[p.point].role == PointRole::kObject) located.push_back(&p);
    if (located.size() != 16u) return {};
    for (size_t i = 0; i < objects.size(); ++i) {
      const LocatedPoint& p = *located[objects[i]];
      if (!p.covariance_m2) return {};
      const Eigen::Vector3d e = p.position_m - c->report.truth.point_position_j[p.point];
      nees[i + 1] += e.dot(p.covariance_m2->ldlt().solve(e));
    }
  }
  return nees;
}

TEST(AdjustTest, CovariancesOfThetaAndObjectsAreHonestOverRuns) {
  constexpr int kRuns = 200;
  const double dof = 3.0 * kRuns;
  const double lo = ChiSquareQuantile(0.0005, dof), hi = ChiSquareQuantile(0.9995, dof);
  // The default: the focal length estimated with the camera's 0.25 % prior.
  const std::vector<double> nees = NeesSums(true, kRuns);
  ASSERT_EQ(nees.size(), 5u);
  for (size_t i = 0; i < nees.size(); ++i) {
    EXPECT_GT(nees[i], lo) << (i == 0 ? "theta" : "object") << " " << i;
    EXPECT_LT(nees[i], hi) << (i == 0 ? "theta" : "object") << " " << i;
    std::cout << (i == 0 ? "theta" : "object") << " NEES sum " << nees[i] << " (" << dof
              << " dof, 99.9 % interval [" << lo << ", " << hi << "])\n";
  }
  // Why it is the default: holding the focal at the model, the 0.25 % error the data
  // declares is left out of the covariance and the corner objects' NEES is ~4x chi-square
  // (the error scales off-centre image coordinates).
  const std::vector<double> held = NeesSums(false, kRuns);
  ASSERT_EQ(held.size(), 5u);
  EXPECT_GT(held[1], 2.0 * hi) << "corner object, focal held";
  std::cout << "focal held: corner object NEES sum " << held[1] << "\n";
}

}  // namespace
}  // namespace boresight::testing
