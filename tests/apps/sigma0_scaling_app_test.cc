// --scale_covariance_by_sigma0 end to end (adjust on data/examples/campaign): off by
// default (the report says the covariance is of the stated sigmas); on, every sd and
// CE90 of points.csv and calibration.csv is sigma0 (calibration.csv's own column) times
// the default run's, the positions unchanged, and the report names the factor.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "app_test_util.h"

namespace boresight::testing {
namespace {

namespace fs = std::filesystem;
const std::string kSource = BORESIGHT_SOURCE_DIR;

// The rows of a CSV without quoted fields (the writers' numeric files), by header name.
std::vector<std::map<std::string, std::string>> Rows(const std::string& text) {
  auto split = [](const std::string& line) {
    std::vector<std::string> out;
    std::istringstream in(line);
    for (std::string f; std::getline(in, f, ',');) out.push_back(f);
    if (!line.empty() && line.back() == ',') out.push_back("");
    return out;
  };
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = split(line);
    std::map<std::string, std::string> row;
    for (size_t i = 0; i < header.size() && i < f.size(); ++i) row[header[i]] = f[i];
    rows.push_back(row);
  }
  return rows;
}

TEST(Sigma0ScalingAppTest, AdjustScalesEverySdBySigma0OnlyWhenAsked) {
  const std::string dir = MakeTempDir("sigma0");
  const std::string set = kSource + "/data/examples/campaign";
  const CommandResult plain =
      RunBoresight("adjust --nocompare --dataset=" + set + " --out=" + dir + "/plain");
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const CommandResult scaled =
      RunBoresight("adjust --nocompare --scale_covariance_by_sigma0 --dataset=" + set +
                   " --out=" + dir + "/scaled");
  ASSERT_EQ(scaled.exit_code, 0) << scaled.err;

  const auto cal_a = Rows(ReadFile(dir + "/plain/calibration.csv"));
  const auto cal_b = Rows(ReadFile(dir + "/scaled/calibration.csv"));
  ASSERT_EQ(cal_a.size(), 1u);
  ASSERT_EQ(cal_b.size(), 1u);
  const double sigma0 = std::stod(cal_a[0].at("sigma0"));
  EXPECT_EQ(cal_a[0].at("sigma0"), cal_b[0].at("sigma0"));
  EXPECT_NE(sigma0, 1.0);  // else the check below could not tell scaled from unscaled
  for (const char* c : {"sd1_arcsec", "sd2_arcsec", "sd3_arcsec", "sd_focal_m"})
    EXPECT_NEAR(std::stod(cal_b[0].at(c)) / std::stod(cal_a[0].at(c)), sigma0, 1e-9) << c;
  EXPECT_EQ(cal_a[0].at("t1_arcsec"), cal_b[0].at("t1_arcsec"));

  const auto pts_a = Rows(ReadFile(dir + "/plain/points.csv"));
  const auto pts_b = Rows(ReadFile(dir + "/scaled/points.csv"));
  ASSERT_EQ(pts_a.size(), pts_b.size());
  int compared = 0;
  for (size_t k = 0; k < pts_a.size(); ++k) {
    EXPECT_EQ(pts_a[k].at("x_m"), pts_b[k].at("x_m"));
    if (pts_a[k].at("sd_e_m").empty()) continue;
    ++compared;
    for (const char* c : {"sd_e_m", "sd_n_m", "sd_u_m", "ce90_m", "le90_m"})
      EXPECT_NEAR(std::stod(pts_b[k].at(c)) / std::stod(pts_a[k].at(c)), sigma0, 1e-9)
          << pts_a[k].at("point_id") << " " << c;
  }
  EXPECT_GT(compared, 10);

  EXPECT_NE(ReadFile(dir + "/plain/report.md")
                .find("covariance of the stated sigmas, not scaled by sigma0^2"),
            std::string::npos);
  EXPECT_NE(
      ReadFile(dir + "/scaled/report.md").find("covariance **scaled by sigma0^2 = "),
      std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace boresight::testing
