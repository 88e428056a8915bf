// The bound split by error source (CramerRaoThetaShares): the shares add up to the bound
// of CramerRaoTheta, and each share is what Ceres' scatter is with only that source on
// (the paper's error budget, ApplyErrorSource), over 400 runs of Table 1 with the
// +-1200 m pointing error; and the one source whose simulation differs from the
// bound's model: pixel rounding of a rigid marker pair.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "ba/calib/ceres_calibration.h"
#include "ba/experiment/cramer_rao.h"
#include "ba/experiment/series.h"
#include "ba/model/units.h"
#include "ba/sim/simulator.h"
#include "ba/stats/chi_square.h"

namespace boresight {
namespace {

TEST(BoundSharesTest, SharesAddUpToTheBound) {
  ImageSet set;
  SimulationReport report;
  CalibrationData data;
  std::string error;
  ASSERT_TRUE(Simulate(ScenarioOptions{}, 7, 1, &set, &error, &report)) << error;
  ASSERT_TRUE(BuildCalibrationData(set, &data, &error)) << error;
  const CalibrationTruth truth = TruthOfSimulation(data, report.truth);
  BoundShares shares;
  ASSERT_TRUE(CramerRaoThetaShares(data, CeresCalibrationOptions{}, truth, &shares, &error))
      << error;
  std::vector<Eigen::Matrix3d> bound;
  ASSERT_TRUE(CramerRaoTheta(data, CeresCalibrationOptions{}, truth, &bound, &error));
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  for (const Eigen::Matrix3d& s : shares.share) sum += s;
  // Two factorisations of one 22-parameter information: 1e-8 relative. (The sum equals
  // the bound for any split of the residuals; that each residual is in the right group
  // is what EachShareIsTheScatterOfThatSourceAlone checks.)
  EXPECT_LT((shares.total - bound[0]).norm(), 1e-8 * bound[0].norm());
  EXPECT_LT((sum - bound[0]).norm(), 1e-8 * bound[0].norm());
}

struct SourceCase {
  ErrorSource source;
  BoundSource bound;
  const char* name;
  bool gaussian_pixels = false;  // pixel noise N(0, 1/12) instead of rounding
};

// Ceres' sample variance over `runs` and the mean share of the bound, per axis.
void Scatter(const SourceCase& sc, int runs, Eigen::Vector3d* var, Eigen::Vector3d* share) {
  ScenarioOptions o;
  ApplyErrorSource(sc.source, &o);
  if (sc.gaussian_pixels) {
    o.rounding = false;
    o.centroid_sigma_px = std::sqrt(1.0 / 12.0);
  }
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum2 = Eigen::Vector3d::Zero();
  *share = Eigen::Vector3d::Zero();
  for (int run = 0; run < runs; ++run) {
    ImageSet set;
    SimulationReport report;
    CalibrationData data;
    std::string error;
    ASSERT_TRUE(Simulate(o, 11, run, &set, &error, &report)) << error;
    ASSERT_TRUE(BuildCalibrationData(set, &data, &error)) << error;
    CalibrationResult result;
    ASSERT_TRUE(SolveCeres(data, CeresCalibrationOptions{}, &result, &error)) << error;
    const Eigen::Vector3d e = result.cameras.at(0).theta_rad - report.truth.theta_rad;
    sum += e;
    sum2 += e.cwiseProduct(e);
    BoundShares shares;
    ASSERT_TRUE(CramerRaoThetaShares(data, CeresCalibrationOptions{},
                                     TruthOfSimulation(data, report.truth), &shares, &error))
        << error;
    *share += shares.share[static_cast<int>(sc.bound)].diagonal();
  }
  const Eigen::Vector3d mean = sum / runs;
  *var = (sum2 - runs * mean.cwiseProduct(mean)) / (runs - 1);
  *share /= runs;
  for (int i = 0; i < 3; ++i)
    std::printf("%-10s t%d: Ceres sd %.4g\", share of the bound %.4g\", variance ratio %.3f\n",
                sc.name, i + 1, std::sqrt((*var)[i]) * kRadToArcsec,
                std::sqrt((*share)[i]) * kRadToArcsec, (*var)[i] / (*share)[i]);
}

TEST(BoundSharesTest, EachShareIsTheScatterOfThatSourceAlone) {
  constexpr int kRuns = 400;
  // Pixel errors as the bound models them: independent, variance p^2/12.
  const SourceCase cases[] = {
      {ErrorSource::kStar, BoundSource::kStarTracker, "star"},
      {ErrorSource::kGps, BoundSource::kGps, "gps"},
      {ErrorSource::kMarkers, BoundSource::kMarkers, "markers"},
      {ErrorSource::kResolution, BoundSource::kPixels, "pixels", true},
      {ErrorSource::kFocal, BoundSource::kFocal, "focal"}};
  // Sample variance over the mean share: chi-square / dof in its 99.9 % interval (the
  // shares vary a little with each run's geometry; the average absorbs it).
  const double lo = ChiSquareQuantile(0.0005, kRuns - 1) / (kRuns - 1);
  const double hi = ChiSquareQuantile(0.9995, kRuns - 1) / (kRuns - 1);
  for (const SourceCase& sc : cases) {
    Eigen::Vector3d var, share;
    Scatter(sc, kRuns, &var, &share);
    for (int i = 0; i < 3; ++i) {
      EXPECT_GT(var[i] / share[i], lo) << sc.name << " t" << i + 1;
      EXPECT_LT(var[i] / share[i], hi) << sc.name << " t" << i + 1;
    }
  }
}

// A characterisation of the simulation, not of a solver: rounding to the pixel grid is
// NOT the bound's independent p^2/12 noise: both markers
// lie on the ground track 933.3 px apart, so in each image their sub-pixel offsets, and
// hence their rounding errors, are tied to one another (same column; rows a fixed
// fraction apart). The scatter of t3 then exceeds the pixels' share by ~45 % in
// variance, which is why Ceres sits above the bound in rounded rows (docs/reproducing.md).
TEST(BoundSharesTest, RoundingOfAMarkerPairIsNotIndependentNoise) {
  constexpr int kRuns = 400;
  const double hi = ChiSquareQuantile(0.9995, kRuns - 1) / (kRuns - 1);
  Eigen::Vector3d var, share;
  Scatter({ErrorSource::kResolution, BoundSource::kPixels, "rounding"}, kRuns, &var, &share);
  EXPECT_GT(var[2] / share[2], hi);
}

}  // namespace
}  // namespace boresight
