// The acceptance test of robust adjustment: a simulated joint set (Table 1's two markers,
// a 4 x 4 object grid, six images from +6.25 to -6.25 deg) with 5 % of its observations
// (a fixed-seed choice) displaced by 20-50 px. RunAdjustment with a Cauchy loss and
// reject_sigma 5 finds exactly those, and every object is within 2 (Mahalanobis, with
// the clean set's covariance) of the clean set's solution; without them the result says
// it fails the chi-square test. The same through the real executable and its files.
#include "ba/georef/adjust.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "io/image_set_io.h"
#include "tests/apps/app_test_util.h"
#include "tests/georef/georef_test_util.h"

namespace boresight::testing {
namespace {

// Six images, so every point is seen six times: an error along the epipolar line of a
// point seen twice only moves the point (zero residual); with six rays it is visible.
ScenarioOptions RobustScenario() {
  ScenarioOptions o;  // Table 1: 2 markers 2.8 km apart
  o.object_grid_n = 4;
  o.object_grid_side_m = 2000.0;
  o.pitches_rad.clear();
  for (int i = 0; i < 6; ++i) o.pitches_rad.push_back((6.25 - 2.5 * i) * kDegToRad);
  return o;
}

struct CorruptedSet {
  std::unique_ptr<GeorefCase> clean;
  ImageSet dirty;
  std::set<int> corrupted;  // observation indices
};

// round(5 %) of the observations, drawn without replacement with a fixed seed, each
// displaced 20-50 px in a random direction.
CorruptedSet Corrupt(uint64_t seed) {
  CorruptedSet c;
  c.clean = SimulateGeoref(RobustScenario(), 51, 0);
  c.dirty = c.clean->set;
  const int n = static_cast<int>(c.dirty.observations.size());
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  std::mt19937_64 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  const int k = static_cast<int>(std::lround(0.05 * n));
  std::uniform_real_distribution<double> size(20.0, 50.0), angle(0.0, 2.0 * M_PI);
  for (int i = 0; i < k; ++i) {
    Observation& o = c.dirty.observations[order[i]];
    const double r = size(rng), a = angle(rng);
    o.col_px += r * std::cos(a);
    o.row_px += r * std::sin(a);
    c.corrupted.insert(order[i]);
  }
  return c;
}

bool HasWarning(const AdjustResult& r, const std::string& text) {
  for (const std::string& w : r.warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

AdjustOptions RobustOptions() {
  AdjustOptions options;
  options.robust = RobustLoss::kCauchy;
  options.robust_scale_px = 3.0;
  options.reject_sigma = 5.0;
  return options;
}

TEST(AdjustRobustTest, CauchyAndRejectionRecoverEveryObjectWithinTwiceTheCleanSd) {
  const CorruptedSet c = Corrupt(52);
  ASSERT_EQ(c.dirty.observations.size(), 108u);  // 18 points x 6 images
  ASSERT_EQ(c.corrupted.size(), 5u);
  std::string error;
  AdjustResult clean, robust;
  ASSERT_TRUE(RunAdjustment(c.clean->set, AdjustOptions{}, &clean, &error)) << error;
  ASSERT_TRUE(RunAdjustment(c.dirty, RobustOptions(), &robust, &error)) << error;
  EXPECT_TRUE(robust.calibration.converged) << robust.calibration.termination;
  // The clean set fits its noise model; the robust fit of the dirty one does too.
  EXPECT_FALSE(HasWarning(clean, "fails the chi-square test")) << clean.warnings.front();
  EXPECT_FALSE(HasWarning(robust, "fails the chi-square test"));

  // Exactly the displaced observations are rejected and marked.
  EXPECT_EQ(robust.calibration.rejected_observations, 5);
  EXPECT_TRUE(HasWarning(robust, "rejected 5 of 108 observations"));
  int marked = 0;
  for (const ObservationResidual& r : robust.calibration.residuals) {
    EXPECT_EQ(r.outlier, c.corrupted.count(r.observation) == 1)
        << "observation " << r.observation;
    marked += r.outlier;
  }
  EXPECT_EQ(marked, 5);

  // Mahalanobis distance to the clean solution in the clean covariance, not per axis:
  // six rays within +-6 deg make each object's ellipsoid a needle (height and along
  // track correlated), and a per-axis test would pass an error across the needle that
  // is many sd in its own direction. d^2 = e^T C^-1 e < 4, i.e. "within 2 sd". An object
  // that lost one of its six observations (2 of 12 rows) differs from the clean fit by
  // ~N(0, C / 5), so d ~ 0.45 chi_3, typically 0.7 (the others barely move): 2 is met by
  // the efficient answer with margin (P(d > 2) ~ 2e-4 per object) and missed by a fit
  // that one 20 px outlier drags (tens of sd, plain least squares below).
  int objects = 0;
  double worst = 0.0;
  for (size_t k = 0; k < c.dirty.points.size(); ++k) {
    if (c.dirty.points[k].role != PointRole::kObject) continue;
    ++objects;
    const LocatedPoint& want = clean.points[k];
    const LocatedPoint& got = robust.points[k];
    ASSERT_TRUE(want.located && got.located) << c.dirty.points[k].id;
    ASSERT_TRUE(want.covariance_m2.has_value()) << c.dirty.points[k].id;
    const Eigen::Vector3d e = got.position_m - want.position_m;
    const double d = std::sqrt(e.dot(want.covariance_m2->ldlt().solve(e)));
    worst = std::max(worst, d);
    EXPECT_LT(d, 2.0) << c.dirty.points[k].id << ": " << e.transpose() << " m";
  }
  EXPECT_EQ(objects, 16);
  // Theta in the same sense.
  const CameraCalibration& tc = clean.calibration.cameras.at(0);
  const Eigen::Vector3d et = robust.calibration.cameras.at(0).theta_rad - tc.theta_rad;
  ASSERT_TRUE(tc.covariance_rad2.has_value());
  const double dt = std::sqrt(et.dot(tc.covariance_rad2->ldlt().solve(et)));
  EXPECT_LT(dt, 2.0);
  std::cout << "robust vs clean: largest object Mahalanobis distance " << worst
            << ", theta " << dt << "\n";

  // Plain least squares on the dirty set: dragged, and it says so.
  AdjustResult plain;
  ASSERT_TRUE(RunAdjustment(c.dirty, AdjustOptions{}, &plain, &error)) << error;
  EXPECT_TRUE(HasWarning(plain, "fails the chi-square test"));
  EXPECT_EQ(plain.calibration.rejected_observations, 0);
  double plain_worst = 0.0;
  for (size_t k = 0; k < c.dirty.points.size(); ++k) {
    if (c.dirty.points[k].role != PointRole::kObject) continue;
    const Eigen::Vector3d e = plain.points[k].position_m - clean.points[k].position_m;
    plain_worst = std::max(
        plain_worst, std::sqrt(e.dot(clean.points[k].covariance_m2->ldlt().solve(e))));
  }
  EXPECT_GT(plain_worst, 2.0);  // the bound above means something
  std::cout << "plain least squares vs clean: largest object Mahalanobis distance "
            << plain_worst << "\n";
}

// The rows of residuals.csv as (image_id, point_id) -> outlier.
std::map<std::pair<std::string, std::string>, int> OutlierColumn(const std::string& csv) {
  std::map<std::pair<std::string, std::string>, int> out;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "image_id,point_id,res_col_px,res_row_px,norm_res,outlier");
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream s(line);
    std::string x;
    while (std::getline(s, x, ',')) f.push_back(x);
    if (f.size() != 6u) {
      ADD_FAILURE() << line;
      continue;
    }
    out[{f[0], f[1]}] = std::stoi(f[5]);
  }
  return out;
}

std::string WarningsSection(const std::string& report) {
  const size_t at = report.find("## Warnings");
  if (at == std::string::npos) return "";
  const size_t next = report.find("\n## ", at + 1);
  return report.substr(at, next == std::string::npos ? std::string::npos : next - at);
}

TEST(AdjustRobustTest, TheCommandMarksAndCountsTheOutliers) {
  const CorruptedSet c = Corrupt(52);
  namespace fs = std::filesystem;
  const std::string dir = MakeTempDir("adjust-robust");
  ASSERT_FALSE(dir.empty());
  std::string error;
  ASSERT_TRUE(fs::create_directory(dir + "/set"));
  ASSERT_TRUE(io::WriteImageSet(c.dirty, dir + "/set", &error)) << error;

  const CommandResult robust =
      RunBoresight("adjust --dataset=" + dir + "/set --out=" + dir +
                   "/robust --robust=cauchy --reject_sigma=5 "
                   "--nocompare");
  EXPECT_EQ(robust.exit_code, 0) << robust.err;
  const auto outlier = OutlierColumn(ReadFile(dir + "/robust/residuals.csv"));
  EXPECT_EQ(outlier.size(), c.dirty.observations.size());
  int marked = 0;
  for (const auto& [key, flag] : outlier) marked += flag;
  EXPECT_EQ(marked, 5);
  for (int o : c.corrupted) {
    const Observation& obs = c.dirty.observations[o];
    const auto it = outlier.find({obs.image_id, obs.point_id});
    ASSERT_NE(it, outlier.end()) << obs.image_id << " " << obs.point_id;
    EXPECT_EQ(it->second, 1) << obs.image_id << " " << obs.point_id;
  }
  const std::string report = ReadFile(dir + "/robust/report.md");
  EXPECT_NE(report.find("robust loss: cauchy (scale 3 px)"), std::string::npos) << report;
  EXPECT_NE(report.find("5 observations rejected (solves: "), std::string::npos) << report;
  EXPECT_NE(WarningsSection(report).find("rejected 5 of 108 observations"),
            std::string::npos)
      << WarningsSection(report);
  EXPECT_EQ(robust.err.find("fails the chi-square test"), std::string::npos)
      << robust.err;
  EXPECT_NE(robust.err.find("boresight adjust: WARNING: rejected 5 of 108"),
            std::string::npos)
      << robust.err;

  const CommandResult plain = RunBoresight("adjust --dataset=" + dir +
                                           "/set --out=" + dir + "/plain --nocompare");
  EXPECT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_NE(
      plain.err.find("boresight adjust: WARNING: the fit fails the chi-square test"),
      std::string::npos)
      << plain.err;
  const std::string plain_report = ReadFile(dir + "/plain/report.md");
  const std::string warnings = WarningsSection(plain_report);
  EXPECT_NE(warnings.find("- the fit fails the chi-square test"), std::string::npos)
      << warnings;
  EXPECT_NE(plain_report.find("outlier rejection: off"), std::string::npos);
  int plain_marked = 0;
  for (const auto& [key, flag] : OutlierColumn(ReadFile(dir + "/plain/residuals.csv")))
    plain_marked += flag;
  EXPECT_EQ(plain_marked, 0);
  fs::remove_all(dir);
}

// A round that would reject every measurement (here sigma_px is stated 300x too small,
// so every residual exceeds 5 "sigma") is refused with a message: RunAdjustment fails,
// `boresight adjust --reject_sigma=5` exits 1 without output (it used to solve the empty
// problem and die of SIGSEGV in the covariance). Run in a child process, so a crash is a
// failure and not the end of the test binary.
TEST(AdjustRobustTest, RejectingEveryObservationFailsWithAMessage) {
  const CorruptedSet c = Corrupt(52);
  ImageSet set = c.clean->set;
  for (Observation& o : set.observations) o.sigma_px = 1e-3;
  AdjustOptions options;
  options.reject_sigma = 5.0;
  EXPECT_EXIT(
      {
        AdjustResult r;
        std::string error;
        const bool ok = RunAdjustment(set, options, &r, &error);
        std::exit(!ok && !error.empty() ? 0 : 3);
      },
      ::testing::ExitedWithCode(0), "");

  namespace fs = std::filesystem;
  const std::string dir = MakeTempDir("adjust-all-rejected");
  ASSERT_FALSE(dir.empty());
  std::string error;
  ASSERT_TRUE(fs::create_directory(dir + "/set"));
  ASSERT_TRUE(io::WriteImageSet(set, dir + "/set", &error)) << error;
  const CommandResult r = RunBoresight("adjust --dataset=" + dir + "/set --out=" + dir +
                                       "/out --reject_sigma=5 --nocompare");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("would reject every one of the"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/out"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace boresight::testing
