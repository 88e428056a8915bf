// The joint adjustment on a Table 1 set with a 4 x 4 object grid: noise-free recovery of
// theta and objects, check points that change nothing, and the two-step comparison.
#include "ba/georef/adjust.h"

#include <gtest/gtest.h>

#include <iostream>

#include "tests/georef/georef_test_util.h"

namespace boresight::testing {
namespace {

ScenarioOptions JointScenario() {
  ScenarioOptions o;  // Table 1: 2 markers 2.8 km apart, two images at +-2.5 deg
  o.object_grid_n = 4;
  o.object_grid_side_m = 2000.0;
  return o;
}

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
  EXPECT_TRUE(r.two_step_done) << r.two_step_error;
}

TEST(AdjustTest, CheckPointsNeverEnterAndTheirErrorsAreReported) {
  ScenarioOptions o = JointScenario();
  o.check_points = {{300.0, -200.0, 0.0}, {-500.0, 400.0, 0.0}};
  const auto c = SimulateGeoref(o, 22, 0);
  AdjustOptions options;
  options.compare_two_step = false;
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
  // Identical up to rounding: the Schur elimination order follows block addresses,
  // which differ between the two problems, so the last bits may differ (1e-9 m and
  // 1e-9 arcsec are 1e-16 relative to the coordinates, i.e. a few ulps).
  EXPECT_LT(
      (with.calibration.cameras[0].theta_rad - without.calibration.cameras[0].theta_rad)
              .norm() *
          kRadToArcsec,
      1e-9);
  EXPECT_NEAR(with.calibration.final_cost, without.calibration.final_cost,
              1e-9 * without.calibration.final_cost);
  double worst = 0.0;
  for (const LocatedPoint& q : without.points) {
    if (!q.located) continue;
    const int k = c->set.PointIndex(reduced.points[q.point].id);
    worst = std::max(worst, (with.points[k].position_m - q.position_m).norm());
  }
  EXPECT_LT(worst, 1e-6);
  std::cout << "adjust with and without check points: largest point difference " << worst
            << " m\n";
}

}  // namespace
}  // namespace boresight::testing
