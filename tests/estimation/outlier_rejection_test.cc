// BuildAndSolve's rejection rounds on a simulated Table 2 calibration (CalibrationSpec)
// with a few sightings displaced by 30 px: with a Cauchy loss and reject_sigma 5 exactly
// the displaced ones are excluded (count, spec flags, PixelResiduals' outlier marks), and
// the solution is that of the clean sightings alone, by plain least squares, within a
// tenth of its standard deviation; with reject_sigma 0 nothing is excluded.
#include "ba/estimation/outlier_rejection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <set>

#include "ba/calib/calibration_spec.h"
#include "ba/estimation/covariance.h"
#include "tests/calib/calib_test_util.h"

namespace boresight {
namespace {

// Table 2 with four markers: 48 sightings, 12 images; rounding noise only in the pixels
// (sigma_px = sqrt(1/12) = 0.29 px, |residual| / sigma_px <= 2.45 for a clean one), so
// 5 sigma is 1.44 px and a 30 px displacement (100 sigma) cannot hide.
constexpr double kDisplacementPx = 30.0;
const std::set<int> kCorrupted = {3, 17, 22, 40};  // sighting indices, fixed

struct Case {
  std::unique_ptr<testing::SimulatedCase> sim;
  ProblemSpec spec;  // every sighting, the corrupted ones displaced
};

Case Corrupted() {
  ScenarioOptions o = testing::Table2();
  o.n_markers = 4;
  Case c;
  c.sim = testing::Simulated(o, 41, 0);
  c.spec = CalibrationSpec(c.sim->data, CeresCalibrationOptions{});
  EXPECT_EQ(c.spec.measurements.size(), 48u);
  for (int m : kCorrupted) {
    // Directions spread round the circle, so no two outliers agree on one correction.
    const double a = 2.0 * M_PI * m / 48.0 + 0.3;
    c.spec.measurements[m].pixel.col_px += kDisplacementPx * std::cos(a);
    c.spec.measurements[m].pixel.row_px += kDisplacementPx * std::sin(a);
  }
  return c;
}

ProblemSpec Robust(ProblemSpec spec) {
  spec.robust = RobustLoss::kCauchy;
  spec.robust_scale_px = 3.0;
  return spec;
}

// Theta and focal of a solved problem with their marginal covariance.
struct Estimate {
  Eigen::Vector3d theta;
  double focal = 0.0;
  Eigen::Vector4d sd = Eigen::Vector4d::Zero();  // theta (3), focal
};

Estimate EstimateOf(EstimationProblem* p) {
  Estimate e;
  e.theta = p->Theta(0);
  e.focal = p->Focal(0);
  CovarianceRequest request;
  request.blocks = {p->theta(0), p->focal(0)};
  CovarianceResult result;
  std::string error;
  EXPECT_TRUE(
      ComputeCovariances(p->problem(), request, CovarianceOptions{}, &result, &error))
      << error;
  if (result.blocks.size() == 2) {
    e.sd.head<3>() = result.blocks[0].diagonal().cwiseSqrt();
    e.sd[3] = std::sqrt(result.blocks[1](0, 0));
  }
  return e;
}

TEST(OutlierRejectionTest, RejectsExactlyTheDisplacedSightingsAndRecoversTheCleanFit) {
  Case c = Corrupted();
  EstimationProblem p;
  SolveReport report;
  RejectionReport rejection;
  std::string error;
  ASSERT_TRUE(BuildAndSolve(Robust(c.spec), SolverSettings{}, RejectionSettings{5.0, 10},
                            {}, &p, &report, &rejection, &error))
      << error;
  ASSERT_TRUE(report.converged) << report.termination;
  EXPECT_EQ(rejection.rejected, static_cast<int>(kCorrupted.size()));
  EXPECT_GE(rejection.rounds, 2);  // one that finds them, one that confirms none is left
  for (size_t m = 0; m < p.spec().measurements.size(); ++m)
    EXPECT_EQ(p.spec().measurements[m].excluded, kCorrupted.count(m) == 1)
        << "sighting " << m;
  const std::vector<ObservationResidual> residuals = p.PixelResiduals();
  ASSERT_EQ(residuals.size(), c.spec.measurements.size());
  for (size_t m = 0; m < residuals.size(); ++m) {
    EXPECT_EQ(residuals[m].observation, c.spec.measurements[m].observation);
    EXPECT_EQ(residuals[m].outlier, kCorrupted.count(m) == 1) << "sighting " << m;
    // The excluded ones still get their residual: ~30 px, far beyond 5 sigma.
    if (kCorrupted.count(m)) {
      EXPECT_GT(residuals[m].norm_res, 50.0) << m;
    } else {
      EXPECT_LT(residuals[m].norm_res, 5.0) << m;
    }
  }

  // The clean sightings alone, by plain least squares: the reference.
  ProblemSpec clean = c.spec;
  for (int m : kCorrupted) clean.measurements[m].excluded = true;
  EstimationProblem reference;
  ASSERT_TRUE(BuildProblem(clean, &reference, &error)) << error;
  SolveReport clean_report;
  ASSERT_TRUE(SolveProblem(&reference, SolverSettings{}, {}, &clean_report, &error))
      << error;
  const Estimate want = EstimateOf(&reference), got = EstimateOf(&p);
  ASSERT_GT(want.sd.minCoeff(), 0.0);
  // The robust fit weighs clean residuals (<= 2.45 sigma, loss scale 10 sigma) by
  // 1 / (1 + s / c^2) >= 0.95 instead of 1: a shift far below a tenth of the sd.
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(std::abs(got.theta[i] - want.theta[i]), want.sd[i] / 10.0) << "t" << i + 1;
    std::cout << "t" << i + 1
              << ": robust - clean = " << (got.theta[i] - want.theta[i]) / want.sd[i]
              << " sd\n";
  }
  EXPECT_LT(std::abs(got.focal - want.focal), want.sd[3] / 10.0);
  std::cout << "focal: robust - clean = " << (got.focal - want.focal) / want.sd[3]
            << " sd; " << rejection.rounds << " solves\n";

  // Every round starts again from the spec's starting values, so the last one is the
  // robust problem of the clean sightings, solved from scratch: equal bit for bit.
  EstimationProblem last;
  ASSERT_TRUE(BuildProblem(Robust(clean), &last, &error)) << error;
  ASSERT_TRUE(SolveProblem(&last, SolverSettings{}, {}, &clean_report, &error)) << error;
  EXPECT_EQ(p.Theta(0), last.Theta(0));
  EXPECT_EQ(report.final_cost, clean_report.final_cost);
}

TEST(OutlierRejectionTest, RejectSigmaZeroExcludesNothing) {
  Case c = Corrupted();
  EstimationProblem p;
  SolveReport report;
  RejectionReport rejection;
  std::string error;
  ASSERT_TRUE(BuildAndSolve(Robust(c.spec), SolverSettings{}, RejectionSettings{0.0, 10},
                            {}, &p, &report, &rejection, &error))
      << error;
  EXPECT_EQ(rejection.rejected, 0);
  EXPECT_EQ(rejection.rounds, 1);
  int large = 0;
  for (const ObservationResidual& r : p.PixelResiduals()) {
    EXPECT_FALSE(r.outlier);
    large += r.norm_res > 5.0;
  }
  for (const MeasurementSpec& m : p.spec().measurements) EXPECT_FALSE(m.excluded);
  // The Cauchy loss alone already leaves the displaced sightings standing out.
  EXPECT_EQ(large, static_cast<int>(kCorrupted.size()));
  EXPECT_EQ(p.problem()->NumResidualBlocks(),
            static_cast<int>(c.spec.measurements.size()) + 1 + 12 * 2 + 4);
}

TEST(OutlierRejectionTest, RefusesInvalidSettings) {
  Case c = Corrupted();
  EstimationProblem p;
  SolveReport report;
  RejectionReport rejection;
  std::string error;
  EXPECT_FALSE(BuildAndSolve(c.spec, SolverSettings{}, RejectionSettings{1.5, 10}, {}, &p,
                             &report, &rejection, &error));
  EXPECT_NE(error.find("reject_sigma must be 0 (off) or >= 2"), std::string::npos)
      << error;
  EXPECT_FALSE(BuildAndSolve(c.spec, SolverSettings{}, RejectionSettings{5.0, 0}, {}, &p,
                             &report, &rejection, &error));
  EXPECT_NE(error.find("max_reject_rounds must be >= 1"), std::string::npos) << error;
}

// Each measurement is judged by its own residual, by its place in the spec:
// MeasurementSpec::observation is the caller's index and need not be set (default -1)
// or unique (it used to be the key, so every measurement was judged by the last one's
// residual).
TEST(OutlierRejectionTest, RejectsByMeasurementWithoutObservationIndices) {
  Case c = Corrupted();
  for (MeasurementSpec& m : c.spec.measurements) m.observation = -1;
  EstimationProblem p;
  SolveReport report;
  RejectionReport rejection;
  std::string error;
  ASSERT_TRUE(BuildAndSolve(Robust(c.spec), SolverSettings{}, RejectionSettings{5.0, 10},
                            {}, &p, &report, &rejection, &error))
      << error;
  EXPECT_EQ(rejection.rejected, static_cast<int>(kCorrupted.size()));
  for (size_t m = 0; m < p.spec().measurements.size(); ++m)
    EXPECT_EQ(p.spec().measurements[m].excluded, kCorrupted.count(m) == 1)
        << "sighting " << m;
}

}  // namespace
}  // namespace boresight
