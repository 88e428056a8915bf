// The joint adjustment through boresight's batched Schur step (the default) against
// Ceres' DENSE_SCHUR on the same noisy sets: the same minimum (theta and every object to
// 1e-10 relative, with both solvers run to their tightest stop) and the same Schur
// covariances, with and without a robust loss on gross errors; and the batched solve
// gives the same bits in every run, on one thread or two.
#include <gtest/gtest.h>

#include "ba/georef/adjust.h"
#include "ba/sim/campaign.h"
#include "io/adjust_report.h"
#include "tests/georef/georef_test_util.h"

namespace boresight::testing {
namespace {

// Both solvers to convergence at rounding level: no function tolerance, so each stops
// when its step is below the parameter tolerance.
AdjustOptions Tight(bool batched) {
  AdjustOptions o;
  o.solver.function_tolerance = 0.0;
  o.solver.batched_schur = batched;
  return o;
}

void ExpectSameMinimum(const ImageSet& set, AdjustOptions batched, AdjustOptions ceres,
                       AdjustResult* batched_result = nullptr,
                       AdjustResult* ceres_result = nullptr) {
  AdjustResult own_a, own_b;
  AdjustResult& a = batched_result ? *batched_result : own_a;
  AdjustResult& b = ceres_result ? *ceres_result : own_b;
  std::string error;
  ASSERT_TRUE(RunAdjustment(set, batched, &a, &error)) << error;
  ASSERT_TRUE(RunAdjustment(set, ceres, &b, &error)) << error;
  EXPECT_EQ(a.schur_structure, "batched");
  EXPECT_NE(b.schur_structure, "batched");
  EXPECT_EQ(a.linear_solver, "DENSE_SCHUR");
  ASSERT_TRUE(a.calibration.converged) << a.calibration.termination;
  ASSERT_TRUE(b.calibration.converged) << b.calibration.termination;
  // The objects are ECEF coordinates near 6.4e6 m, resolved to one ulp (9.3e-10 m) at a
  // minimum: that alone moves the cost by ~1e-11 relative (seen: 5e-12).
  EXPECT_NEAR(a.calibration.final_cost, b.calibration.final_cost,
              1e-10 * b.calibration.final_cost);
  ASSERT_EQ(a.calibration.cameras.size(), b.calibration.cameras.size());
  for (size_t c = 0; c < a.calibration.cameras.size(); ++c) {
    const CameraCalibration& x = a.calibration.cameras[c];
    const CameraCalibration& y = b.calibration.cameras[c];
    EXPECT_LE((x.theta_rad - y.theta_rad).norm(), 1e-10 * y.theta_rad.norm())
        << x.theta_rad.transpose() << " vs " << y.theta_rad.transpose();
    ASSERT_TRUE(x.covariance_rad2.has_value() && y.covariance_rad2.has_value());
    EXPECT_LE((*x.covariance_rad2 - *y.covariance_rad2).norm(),
              1e-8 * y.covariance_rad2->norm());
  }
  ASSERT_EQ(a.points.size(), b.points.size());
  int compared = 0;
  for (size_t k = 0; k < a.points.size(); ++k) {
    const LocatedPoint& p = a.points[k];
    const LocatedPoint& q = b.points[k];
    ASSERT_EQ(p.located, q.located) << set.points[k].id;
    if (!p.located) continue;
    ++compared;
    // Both stop at a step below 1e-14 of |x| (~4e-7 m with ECEF coordinates): seen
    // 1.4e-8 m, 2e-15 relative, a millionth of the points' sd.
    EXPECT_LE((p.position_m - q.position_m).norm(), 1e-10 * q.position_m.norm())
        << set.points[k].id;
    ASSERT_EQ(p.covariance_m2.has_value(), q.covariance_m2.has_value());
    if (p.covariance_m2) {
      EXPECT_LE((*p.covariance_m2 - *q.covariance_m2).norm(),
                1e-8 * q.covariance_m2->norm())
          << set.points[k].id;
    }
  }
  EXPECT_GE(compared, 16);
}

TEST(AdjustBatchedTest, ReachesCeresMinimumWithTheSameCovariances) {
  const auto c = SimulateGeoref(JointScenario(), 31, 0);
  ExpectSameMinimum(c->set, Tight(true), Tight(false));
}

TEST(AdjustBatchedTest, ReachesCeresMinimumUnderAHuberLossWithGrossErrors) {
  const auto c = SimulateGeoref(JointScenario(), 32, 0);
  ImageSet set = c->set;
  // Three observations 40 px off: the loss's outer branch.
  for (size_t i = 0; i < set.observations.size(); i += set.observations.size() / 3)
    set.observations[i].col_px += 40.0;
  AdjustOptions batched = Tight(true), ceres = Tight(false);
  batched.robust = ceres.robust = RobustLoss::kHuber;
  ExpectSameMinimum(set, batched, ceres);
}

// Three passes of a nadir strip (scripts/scale-sparse.sh's shape made small: 12 images
// a pass 600 m apart with a 6000 m footprint, 120 objects and 30 markers a pass, each
// point seen in 3 to 11 images of its own pass): a reduced system of 3 x 12 x 6 image
// columns and theta's and the focal length's 4 shared columns, in one part a pass.
ImageSet ThreePassStrip(uint64_t seed) {
  constexpr int kImages = 12;
  constexpr double kStepM = 600.0, kFootprintM = 6000.0;
  // The object field's ends half a step inside where coverage falls below 3.
  const double half_field =
      0.5 * (kImages - 1) * kStepM + 0.5 * kFootprintM - 2.5 * kStepM;
  ScenarioOptions o;
  o.pitches_rad.assign(kImages, 0.0);
  o.aim = AimMode::kTarget;
  o.aim_step_m = kStepM;
  o.pointing_error_m = 0.0;
  o.sensor_cols = o.sensor_rows = 2000;
  o.n_markers = 0;
  o.marker_grid_n = 10;
  o.marker_grid_rows = 3;
  o.marker_grid_side_m = o.object_grid_side_m = 2.0 * half_field;
  o.marker_grid_cross_m = o.object_grid_cross_m = 5400.0;
  o.object_grid_n = 40;
  o.object_grid_rows = 3;
  CampaignOptions c;
  c.passes = 3;
  c.span_days = 2.0;
  ImageSet set;
  std::string error;
  EXPECT_TRUE(SimulateCampaign(o, c, seed, 0, &set, &error)) << error;
  return set;
}

// With the dense limit between a part's size and the whole system's, Ceres solves it
// by SPARSE_SCHUR and the batched step part by part: the same minimum and covariances.
TEST(AdjustBatchedTest, ByPartsReachesCeresSparseSchurMinimum) {
  const ImageSet set = ThreePassStrip(35);
  AdjustOptions batched = Tight(true), ceres = Tight(false);
  batched.solver.dense_schur_max_columns = ceres.solver.dense_schur_max_columns = 100;
  AdjustResult a, b;
  ExpectSameMinimum(set, batched, ceres, &a, &b);
  EXPECT_EQ(b.linear_solver, "SPARSE_SCHUR");
  EXPECT_EQ(a.reduced_columns, 3 * 12 * 6 + 4);
  EXPECT_EQ(a.reduced_parts, 3);
  EXPECT_EQ(a.reduced_shared, 4);
  EXPECT_EQ(a.largest_part_columns, 12 * 6 + 4);
  // The timing line and the report name the parts.
  EXPECT_NE(io::AdjustTimingLine(a).find(
                "DENSE_SCHUR on 220 reduced columns in 3 parts of at most 76 columns (4 "
                "shared), eliminator batched"),
            std::string::npos)
      << io::AdjustTimingLine(a);
  EXPECT_EQ(io::AdjustTimingLine(b).find(" parts of at most "), std::string::npos);
  // A part over the limit: Ceres' SPARSE_SCHUR for the batched setting too.
  batched.solver.dense_schur_max_columns = 75;
  AdjustResult over;
  std::string error;
  ASSERT_TRUE(RunAdjustment(set, batched, &over, &error)) << error;
  EXPECT_EQ(over.linear_solver, "SPARSE_SCHUR");
  EXPECT_NE(over.schur_structure, "batched");
  EXPECT_EQ(over.reduced_parts, 0);
}

// And the same on two threads as on one: the work is cut into the same fixed pieces.
// Twelve images (Table 2's pitches): a reduced system of over 64 columns.
TEST(AdjustBatchedTest, GivesTheSameBitsInEveryRunOnOneOrTwoThreads) {
  ScenarioOptions o = JointScenario();
  o.pitches_rad.clear();
  for (int i = 0; i < 12; ++i)
    o.pitches_rad.push_back((25.0 - 50.0 * i / 11.0) * kDegToRad);
  const auto c = SimulateGeoref(o, 33, 0);
  AdjustOptions two;
  two.solver.schur_threads = 2;
  AdjustResult a, b;
  std::string error;
  ASSERT_TRUE(RunAdjustment(c->set, AdjustOptions{}, &a, &error)) << error;
  ASSERT_TRUE(RunAdjustment(c->set, two, &b, &error)) << error;
  EXPECT_EQ(a.schur_structure, "batched");
  EXPECT_GE(a.reduced_columns, 64);
  EXPECT_EQ(a.calibration.cameras[0].theta_rad, b.calibration.cameras[0].theta_rad);
  EXPECT_EQ(a.calibration.final_cost, b.calibration.final_cost);
  for (size_t k = 0; k < a.points.size(); ++k) {
    EXPECT_EQ(a.points[k].position_m, b.points[k].position_m);
    if (a.points[k].covariance_m2) {
      EXPECT_EQ(*a.points[k].covariance_m2, *b.points[k].covariance_m2);
    }
  }
}

TEST(AdjustBatchedTest, AnIterationLimitIsAnUnconvergedReport) {
  const auto c = SimulateGeoref(JointScenario(), 34, 0);
  AdjustOptions o;
  o.solver.max_iterations = 1;
  AdjustResult r;
  std::string error;
  ASSERT_TRUE(RunAdjustment(c->set, o, &r, &error)) << error;
  EXPECT_EQ(r.schur_structure, "batched");
  EXPECT_FALSE(r.calibration.converged);
  EXPECT_EQ(r.calibration.iterations, 1);
  EXPECT_NE(r.calibration.termination.find("NO_CONVERGENCE"), std::string::npos)
      << r.calibration.termination;
}

}  // namespace
}  // namespace boresight::testing
