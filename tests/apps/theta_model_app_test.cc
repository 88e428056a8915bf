// A time-varying boresight through the executable: simulate a campaign, calibrate it
// with --theta_model, and check theta_model.csv and theta_per_image.csv against
// FLIGHT-DATA.md's columns, each exposure's theta against the model recomputed from
// theta_model.csv's terms and the exposure's u and days (an independent evaluation of
// the written numbers), and the warning that calibration.csv holds theta0; then georef
// and rpc applying the model (--theta_model_csv) and adjust estimating it, on a
// noise-free campaign whose check points fall on their truth only when each image
// gets its own theta.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "tests/apps/app_test_util.h"

namespace boresight::testing {
namespace {

namespace fs = std::filesystem;
const std::string kSource = BORESIGHT_SOURCE_DIR;

std::vector<std::vector<std::string>> Csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::istringstream l(line);
    for (std::string f; std::getline(l, f, ',');) fields.push_back(f);
    rows.push_back(fields);
  }
  return rows;
}

class ThetaModelAppTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = MakeTempDir("theta"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string dir_;
};

TEST_F(ThetaModelAppTest, CalibrateWritesTheTermsAndEachExposuresTheta) {
  const CommandResult sim =
      RunBoresight("simulate --flagfile=" + kSource +
                   "/data/experiments/campaign.flags --campaign_passes=6 "
                   "--campaign_days=40 --out=" +
                   dir_ + "/set --seed=2");
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  EXPECT_NE(sim.out.find("a campaign of 6 passes over 40 days"), std::string::npos)
      << sim.out;
  EXPECT_TRUE(fs::exists(dir_ + "/set/truth/theta_model.csv"));
  const CommandResult cal =
      RunBoresight("calibrate --dataset=" + dir_ +
                   "/set --theta_model=drift+orbital:1 --out=" + dir_ + "/cal");
  ASSERT_EQ(cal.exit_code, 0) << cal.err;
  EXPECT_NE(cal.out.find("CAM1 rate_per_day:"), std::string::npos) << cal.out;
  EXPECT_NE(cal.err.find("calibration.csv holds theta0"), std::string::npos) << cal.err;

  const auto model = Csv(ReadFile(dir_ + "/cal/theta_model.csv"));
  ASSERT_EQ(model.size(), 5u);
  EXPECT_EQ(model[0],
            (std::vector<std::string>{"camera_id", "term", "t1_arcsec", "t2_arcsec",
                                      "t3_arcsec", "sd1_arcsec", "sd2_arcsec",
                                      "sd3_arcsec", "extra_t0_utc", "extra_t_last_utc"}));
  const std::vector<std::string> terms = {"theta0", "rate_per_day", "cos1", "sin1"};
  double c[4][3];
  for (int j = 0; j < 4; ++j) {
    EXPECT_EQ(model[j + 1][1], terms[j]);
    for (int a = 0; a < 3; ++a) c[j][a] = std::stod(model[j + 1][2 + a]);
  }
  const auto per_image = Csv(ReadFile(dir_ + "/cal/theta_per_image.csv"));
  const auto images = Csv(ReadFile(dir_ + "/set/images.csv"));
  ASSERT_EQ(per_image.size(), images.size());
  EXPECT_EQ(per_image[0], (std::vector<std::string>{
                              "image_id", "u_deg", "t1_arcsec", "t2_arcsec", "t3_arcsec",
                              "sd1_arcsec", "sd2_arcsec", "sd3_arcsec"}));
  // The file has no days column: each row's theta less theta0 and the orbital terms at
  // its u must be rate * days with one days for all three angles, within [0, 40].
  for (size_t i = 1; i < per_image.size(); ++i) {
    const double u = std::stod(per_image[i][1]) * M_PI / 180.0;
    double days[3];
    for (int a = 0; a < 3; ++a) {
      const double theta = std::stod(per_image[i][2 + a]);
      days[a] =
          (theta - c[0][a] - c[2][a] * std::cos(u) - c[3][a] * std::sin(u)) / c[1][a];
    }
    EXPECT_NEAR(days[0], days[1], 1e-6) << per_image[i][0];
    EXPECT_NEAR(days[0], days[2], 1e-6) << per_image[i][0];
    EXPECT_GE(days[0], -1e-6);
    EXPECT_LE(days[0], 40.0 + 1e-2);
    EXPECT_GT(std::stod(per_image[i][5]), 0.0);
  }
  const std::string report = ReadFile(dir_ + "/cal/report.md");
  EXPECT_NE(report.find("## Boresight over time (--theta_model=drift+orbital:1)"),
            std::string::npos);
  EXPECT_NE(report.find("The data support **"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir_ + "/cal/theta_CAM1.dat"));
  EXPECT_TRUE(fs::exists(dir_ + "/cal/theta_time_CAM1.gp"));
  EXPECT_TRUE(fs::exists(dir_ + "/cal/theta_u_CAM1.gp"));
}

// "check points: N, RMSE E/N/U e/n/u m, ..." -> the largest of e, n, u.
double CheckRmse(const std::string& out) {
  const size_t at = out.find("RMSE E/N/U ");
  if (at == std::string::npos) return -1.0;
  std::istringstream in(out.substr(at + 11));
  double e, n, u;
  char slash;
  in >> e >> slash >> n >> slash >> u;
  return std::max({e, n, u});
}

TEST_F(ThetaModelAppTest, GeorefRpcAndAdjustApplyTheModelAtEachImage) {
  const CommandResult sim = RunBoresight(
      "simulate --flagfile=" + kSource +
      "/data/experiments/campaign.flags --campaign_passes=6 --campaign_days=40 "
      "--check_points='0,0,0;800,-600,0' --star_tracker_error=false --gps_error=false "
      "--marker_error=false --rounding=false --out=" +
      dir_ + "/set --seed=3");
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  const std::string set = " --dataset=" + dir_ + "/set";
  const CommandResult cal = RunBoresight(
      "calibrate" + set + " --theta_model=drift+orbital:1 --out=" + dir_ + "/cal");
  ASSERT_EQ(cal.exit_code, 0) << cal.err;
  EXPECT_TRUE(fs::exists(dir_ + "/cal/theta_model_covariance.csv"));
  const std::string calibration = " --calibration=" + dir_ + "/cal/calibration.csv";
  const std::string model = " --theta_model_csv=" + dir_ + "/cal/theta_model.csv";

  // The model at each image: every check point on its truth (noise-free: 1 mm).
  const CommandResult with =
      RunBoresight("georef" + set + calibration + model + " --out=" + dir_ + "/geo");
  ASSERT_EQ(with.exit_code, 0) << with.err;
  EXPECT_GE(CheckRmse(with.out), 0.0) << with.out;
  EXPECT_LT(CheckRmse(with.out), 1e-3) << with.out;
  const std::string report = ReadFile(dir_ + "/geo/report.md");
  EXPECT_NE(report.find("## Boresight over time"), std::string::npos);
  EXPECT_NE(report.find("| CAM1 | drift+orbital:1 |"), std::string::npos);
  EXPECT_EQ(report.find("nan"), std::string::npos);
  EXPECT_NE(with.out.find("mean NEES"), std::string::npos) << with.out;

  // theta0 as a constant: metres off (the truth drifts 0.02"/day and swings 2"), and
  // stderr says the model beside the calibration was not applied.
  const CommandResult without =
      RunBoresight("georef" + set + calibration + " --out=" + dir_ + "/geo0");
  ASSERT_EQ(without.exit_code, 0) << without.err;
  EXPECT_GT(CheckRmse(without.out), 1.0) << without.out;
  EXPECT_NE(without.err.find("theta_model.csv lies beside the calibration"),
            std::string::npos)
      << without.err;

  // rpc applies it as well: its report names the model.
  const CommandResult rpc =
      RunBoresight("rpc" + set + calibration + model + " --out=" + dir_ + "/rpc");
  ASSERT_EQ(rpc.exit_code, 0) << rpc.err;
  EXPECT_NE(ReadFile(dir_ + "/rpc/report.md").find("| CAM1 | drift+orbital:1 |"),
            std::string::npos);

  // adjust estimates the model with the objects: terms on the truth (noise-free), the
  // files as calibrate's, and its check points on theirs.
  const CommandResult adjust = RunBoresight(
      "adjust" + set + " --theta_model=drift+orbital:1 --out=" + dir_ + "/adj");
  ASSERT_EQ(adjust.exit_code, 0) << adjust.err;
  EXPECT_LT(CheckRmse(adjust.out), 1e-3) << adjust.out;
  const auto terms = Csv(ReadFile(dir_ + "/adj/theta_model.csv"));
  const auto truth = Csv(ReadFile(dir_ + "/set/truth/theta_model.csv"));
  ASSERT_EQ(terms.size(), 5u);
  for (size_t j = 1; j < terms.size(); ++j) {
    const std::vector<std::string>* t = nullptr;
    for (const auto& row : truth)
      if (row.size() > 4 && row[1] == terms[j][1]) t = &row;
    ASSERT_NE(t, nullptr) << terms[j][1];
    // Noise-free, the solve stops at its tolerances: an error of 1e-4 of the term's
    // own sd (t3, told 70 times less well, by ~1e-3").
    for (int a = 0; a < 3; ++a)
      EXPECT_NEAR(std::stod(terms[j][2 + a]), std::stod((*t)[2 + a]),
                  1e-4 * std::max(1.0, std::stod(terms[j][5 + a])))
          << terms[j][1] << " t" << a + 1;
  }
  EXPECT_TRUE(fs::exists(dir_ + "/adj/theta_per_image.csv"));
  EXPECT_TRUE(fs::exists(dir_ + "/adj/theta_model_covariance.csv"));
  EXPECT_NE(ReadFile(dir_ + "/adj/report.md").find("## Boresight over time"),
            std::string::npos);
}

}  // namespace
}  // namespace boresight::testing
