// End-to-end checks of the geo-referencing outputs of `boresight plan` (the Cramer-Rao
// bound of the objects, a sweep over pitch, objects_bound.csv and the object_sd plot
// files) and of the experiment's error ellipses (ellipses.dat / ellipses.gp beside
// objects.csv, equal after a merge of shards). gnuplot may or may not be installed: the
// PNGs are checked only when it is.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "command_test_util.h"

namespace {

namespace fs = std::filesystem;

std::string Dir(const std::string& name) {
  return boresight::testing::ScratchPath("plan_georef_test", name);
}
using boresight::testing::RunBoresight;
std::string Read(const std::string& path) { return boresight::testing::ReadWhole(path); }

// The non-comment, non-empty lines of a gnuplot data block file, split on whitespace.
std::vector<std::vector<std::string>> DataLines(const std::string& text) {
  std::vector<std::vector<std::string>> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    out.emplace_back();
    for (std::string f; fields >> f;) out.back().push_back(f);
  }
  return out;
}

bool Gnuplot() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

std::string Flagfile(const std::string& table) {
  return std::string(" --flagfile=") + BORESIGHT_SOURCE_DIR + "/data/experiments/" +
         table + ".flags";
}

TEST(PlanGeorefTest, BoundOfTheObjectsAgainstPitchWithPlotFiles) {
  const std::string out = Dir("plan-t3");
  ASSERT_EQ(RunBoresight("plan" + Flagfile("table3") +
                         " --row=1 --draws=2 '--sweep=pitches_deg:2.5,-2.5;24.8,-25.1' "
                         "--target_sd_m=6 --out=" +
                         out),
            0);
  const std::string md = Read(out + "/plan.md");
  EXPECT_NE(md.find("Cramer-Rao bound of the objects' positions"), std::string::npos);
  // The output states what the bound includes.
  for (const char* included :
       {"collinearity of the object's observations",
        "star-tracker attitude and GPS position", "height prior",
        "theta unknown with the covariance of the calibration's bound",
        "table1.flags --pointing_error_m=0"})
    EXPECT_NE(md.find(included), std::string::npos) << included;

  const std::string csv = Read(out + "/objects_bound.csv");
  EXPECT_EQ(
      csv.substr(0, csv.find('\n')),
      "value,object,method,n_images,draws,sd_x_m,sd_y_m,sd_z_m,sd_e_m,sd_n_m,sd_u_m");
  EXPECT_EQ(DataLines(csv).size(), 1u + 2 * 16);

  const auto dat = DataLines(Read(out + "/object_sd.dat"));
  ASSERT_EQ(dat.size(), 2u);
  for (const auto& line : dat) ASSERT_EQ(line.size(), 14u);
  EXPECT_EQ(dat[0][1], "2.5,-2.5");
  EXPECT_EQ(dat[1][1], "24.8,-25.1");
  // Columns 3-8: smallest and largest sd X, Y, Z; the wider base shrinks every one, and
  // the +-2.5 deg pair is long along the vertical (tens of metres, docs/reproducing.md).
  for (int c = 2; c < 8; ++c) EXPECT_GT(std::stod(dat[0][c]), std::stod(dat[1][c])) << c;
  EXPECT_LE(std::stod(dat[0][2]), std::stod(dat[0][3]));
  EXPECT_GT(std::stod(dat[0][7]), 20.0);
  EXPECT_LT(std::stod(dat[1][7]), 10.0);

  const std::string gp = Read(out + "/object_sd.gp");
  EXPECT_NE(gp.find("plot 'object_sd.dat' using 1:9:xtic(2)"), std::string::npos);
  EXPECT_NE(gp.find("title 'up, largest'"), std::string::npos);
  EXPECT_NE(gp.find("set title 'table3: Cramer-Rao bound of the object sd, row 1"),
            std::string::npos)
      << gp;
  // Columns 9-11 the largest, 12-14 the smallest sd E, N, U.
  for (const auto& line : dat)
    for (int c = 8; c < 11; ++c)
      EXPECT_LE(std::stod(line[c + 3]), std::stod(line[c])) << c;
  EXPECT_NE(gp.find("set output 'object_sd.png'"), std::string::npos);
  EXPECT_NE(gp.find("title 'target'"), std::string::npos);
  if (Gnuplot()) {
    EXPECT_GT(fs::file_size(out + "/object_sd.png"), 0u);
  }
  // An existing --out is refused.
  EXPECT_EQ(RunBoresight("plan" + Flagfile("table3") + " --row=1 --draws=1 --out=" + out),
            2);
}

TEST(PlanGeorefTest, SingleImageRowsAndUsage) {
  const std::string out = Dir("plan-t4");
  ASSERT_EQ(RunBoresight("plan" + Flagfile("table4") + " --row=3 --draws=2 --out=" + out),
            0);
  EXPECT_NE(Read(out + "/plan.md").find("| 16 single |"), std::string::npos);
  // Without a calibration before it, the bound needs theta and the focal length stated.
  EXPECT_EQ(RunBoresight("plan" + Flagfile("table3") + " --draws=1"), 2);
  EXPECT_EQ(RunBoresight("plan" + Flagfile("table3") +
                         " --draws=1 --plan_theta=known --plan_focal=prior"),
            0);
  EXPECT_EQ(RunBoresight("plan" + Flagfile("table3") + " --draws=1 --row=no_such_row"),
            2);
  EXPECT_EQ(
      RunBoresight("plan" + Flagfile("table3") + " --draws=1 --row=1 --plan_focal=x"), 2);
  EXPECT_EQ(RunBoresight("plan" + Flagfile("table3") +
                         " --draws=1 --row=1 --plan_height_sigma_m=0"),
            2);
  // A calibration scenario still gives the angles' bound.
  EXPECT_EQ(RunBoresight("plan" + Flagfile("table1") + " --draws=1 --row=60A"), 0);
}

TEST(PlanGeorefTest, ExperimentWritesTheObjectsErrorEllipses) {
  const std::string base = "experiment" + Flagfile("table3") +
                           " --runs=6 --only_rows=1,5 --progress=never --threads=1 ";
  ASSERT_EQ(RunBoresight(base + "--out=" + Dir("t3")), 0);
  const std::string dat = Read(Dir("t3") + "/ellipses.dat");
  const auto lines = DataLines(dat);
  ASSERT_EQ(lines.size(), 2u * 16) << "two rows, one solver, 16 objects";
  EXPECT_NE(dat.find("# block 1: row 5 solver multi"), std::string::npos);
  for (const auto& l : lines) {
    ASSERT_EQ(l.size(), 14u);
    EXPECT_EQ(l[3], "6");  // runs
    const double sd_e = std::stod(l[6]), sd_n = std::stod(l[7]);
    const double a1 = std::stod(l[9]), b1 = std::stod(l[10]), angle = std::stod(l[11]);
    const double a95 = std::stod(l[12]), b95 = std::stod(l[13]);
    // The axes are the covariance's principal axes: the trace is kept.
    EXPECT_NEAR(a1 * a1 + b1 * b1, sd_e * sd_e + sd_n * sd_n, 1e-9 * (a1 * a1 + b1 * b1));
    EXPECT_GE(a1, b1);
    EXPECT_GT(angle, -90.0);
    EXPECT_LE(angle, 90.0);
    EXPECT_NEAR(a95 / a1, std::sqrt(-2.0 * std::log(0.05)), 1e-9);
    EXPECT_NEAR(b95 / b1, std::sqrt(-2.0 * std::log(0.05)), 1e-9);
  }
  const std::string gp = Read(Dir("t3") + "/ellipses.gp");
  EXPECT_NE(gp.find("with ellipses"), std::string::npos);
  EXPECT_NE(gp.find("set output 'ellipses_5_multi.png'"), std::string::npos);
  if (Gnuplot()) {
    EXPECT_GT(fs::file_size(Dir("t3") + "/ellipses_1_multi.png"), 0u);
    EXPECT_GT(fs::file_size(Dir("t3") + "/ellipses_5_multi.png"), 0u);
  }
  // A merge of shards rebuilds the same ellipses from runs.csv and objects.csv.
  for (int k = 1; k <= 2; ++k)
    ASSERT_EQ(RunBoresight(base + "--shard=" + std::to_string(k) +
                           "/2 --out=" + Dir("t3-s" + std::to_string(k))),
              0);
  ASSERT_EQ(RunBoresight("merge --inputs=" + Dir("t3-s1") + "," + Dir("t3-s2") +
                         " --out=" + Dir("t3-merged")),
            0);
  EXPECT_EQ(Read(Dir("t3-merged") + "/ellipses.dat"), dat);
  // A calibration table has no objects and no ellipse files.
  ASSERT_EQ(RunBoresight("experiment" + Flagfile("table1") +
                         " --runs=2 --only_rows=1 --progress=never --out=" + Dir("t1")),
            0);
  EXPECT_FALSE(fs::exists(Dir("t1") + "/ellipses.dat"));
}

}  // namespace
