// Fit failures said out loud through the real executable: the campaign set with every
// sigma divided by 3600 fails calibrate's chi-square test, one iteration does not
// converge; each is the first stderr line (WARNING, what to try) and the first under
// report.md's Warnings. adjust's second truth section says it is the two-step result's.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app_test_util.h"
#include "io/number_format.h"

namespace boresight::testing {
namespace {

namespace fs = std::filesystem;
const std::string kCampaign =
    std::string(BORESIGHT_SOURCE_DIR) + "/data/examples/campaign";

// Every sigma_* field of the CSV file divided by `factor`.
void DivideSigmas(const std::string& path, double factor) {
  std::istringstream in(ReadFile(path));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream h(line);
  for (std::string f; std::getline(h, f, ',');) header.push_back(f);
  std::string out = line + "\n";
  while (std::getline(in, line)) {
    std::vector<std::string> row;
    std::stringstream r(line);
    for (std::string f; std::getline(r, f, ',');) row.push_back(f);
    row.resize(header.size());
    for (size_t i = 0; i < row.size(); ++i) {
      if (header[i].rfind("sigma_", 0) == 0 && !row[i].empty())
        row[i] = io::FormatNumber(std::stod(row[i]) / factor);
      out += (i ? "," : "") + row[i];
    }
    out += "\n";
  }
  std::ofstream(path, std::ios::trunc) << out;
}

std::string FirstLine(const std::string& text) { return text.substr(0, text.find('\n')); }

TEST(FitWarningsAppTest, ARejectedChiSquareIsTheFirstWarningEverywhere) {
  const std::string dir = MakeTempDir("fitwarn");
  ASSERT_FALSE(dir.empty());
  fs::copy(kCampaign, dir + "/set", fs::copy_options::recursive);
  for (const char* f : {"images.csv", "observations.csv", "points.csv"})
    DivideSigmas(dir + "/set/" + f, 3600.0);
  const CommandResult r =
      RunBoresight("calibrate --dataset=" + dir + "/set --out=" + dir + "/cal");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // sigma0 of the unscaled set is 1.29 (validate --diagnose): 3600 times that here.
  EXPECT_EQ(
      FirstLine(r.err).rfind("boresight calibrate: WARNING: ceres: the fit fails the "
                             "chi-square test: sigma0 = 4628 with 5 degrees of "
                             "freedom",
                             0),
      0u)
      << r.err;
  EXPECT_NE(FirstLine(r.err).find("; check the stated sigmas and their units"),
            std::string::npos);
  const std::string report = ReadFile(dir + "/cal/report.md");
  const std::string warnings = report.substr(report.find("## Warnings\n\n") + 13);
  EXPECT_EQ(FirstLine(warnings), "- " + FirstLine(r.err).substr(30)) << warnings;
  fs::remove_all(dir);
}

// One iteration cannot converge; --allow_unconverged writes the result, said first.
TEST(FitWarningsAppTest, AnUnconvergedSolveKeptIsTheFirstWarning) {
  const std::string dir = MakeTempDir("unconverged");
  ASSERT_FALSE(dir.empty());
  const CommandResult r =
      RunBoresight("calibrate --dataset=" + kCampaign +
                   " --max_iterations=1 --allow_unconverged --out=" + dir + "/cal");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(
      FirstLine(r.err).rfind("boresight calibrate: WARNING: ceres: did not converge "
                             "(NO_CONVERGENCE",
                             0),
      0u)
      << r.err;
  EXPECT_NE(FirstLine(r.err).find("; try a larger --max_iterations"), std::string::npos);
  const std::string report = ReadFile(dir + "/cal/report.md");
  const std::string warnings = report.substr(report.find("## Warnings\n\n") + 13);
  EXPECT_EQ(FirstLine(warnings), "- " + FirstLine(r.err).substr(30)) << warnings;
  fs::remove_all(dir);
}

TEST(FitWarningsAppTest, AdjustLabelsTheTwoStepTruthSection) {
  const std::string dir = MakeTempDir("twostep");
  ASSERT_FALSE(dir.empty());
  const CommandResult r =
      RunBoresight("adjust --dataset=" + kCampaign + " --out=" + dir + "/adj");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string report = ReadFile(dir + "/adj/report.md");
  const size_t joint = report.find("\n## Against the simulator's truth (truth/");
  const size_t two = report.find("\n## Against the simulator's truth, two-step result (");
  ASSERT_NE(joint, std::string::npos) << report;
  ASSERT_NE(two, std::string::npos) << report;
  EXPECT_LT(joint, report.find("\n## Compared with calibrate-then-georef"));
  EXPECT_GT(two, report.find("\n## Compared with calibrate-then-georef"));
  EXPECT_EQ(report.find("\n## Against the simulator's truth (truth/", joint + 1),
            std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace boresight::testing
