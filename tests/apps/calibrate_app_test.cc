// End to end through the real executable: simulate a Table 1 set, calibrate it with
// every solver, and check the files (a pinhole camera: exactly the four of before the
// interior plots); a wide camera with distortion gets its plots and the report points
// to them; usage errors exit 2 and leave nothing; an unobservable angle is refused
// (exit 1, named) or held on request (written empty).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <vector>

#include "app_test_util.h"

namespace boresight::testing {
namespace {

namespace fs = std::filesystem;
const std::string kSource = BORESIGHT_SOURCE_DIR;

class CalibrateAppTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = MakeTempDir("calib"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string dir_;
};

TEST_F(CalibrateAppTest, SimulateThenCalibrateWithEverySolver) {
  const CommandResult sim = RunBoresight("simulate --flagfile=" + kSource +
                                         "/data/experiments/table1.flags --seed=4 --out=" +
                                         dir_ + "/set");
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  const CommandResult cal =
      RunBoresight("calibrate --dataset=" + dir_ + "/set --solver=all --out=" + dir_ + "/cal");
  ASSERT_EQ(cal.exit_code, 0) << cal.err;
  const std::string csv = ReadFile(dir_ + "/cal/calibration.csv");
  // Header + one row per solver, ceres first.
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5) << csv;
  EXPECT_NE(csv.find("\nCAM1,ceres,"), std::string::npos) << csv;
  EXPECT_LT(csv.find(",ceres,"), csv.find(",iterated,"));
  std::vector<std::string> files;
  for (const fs::directory_entry& e : fs::directory_iterator(dir_ + "/cal"))
    files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  // The four files, the angles and the per-image residual plots (their PNGs when
  // gnuplot is there).
  const bool gnuplot = std::system("command -v gnuplot >/dev/null 2>&1") == 0;
  std::vector<std::string> expected = {"angles_CAM1.dat", "angles_CAM1.gp"};
  if (gnuplot) expected.push_back("angles_CAM1.png");
  for (const char* f : {"calibration.csv", "points.csv", "report.md",
                        "residual_vectors_CAM1.dat", "residual_vectors_CAM1.gp"})
    expected.push_back(f);
  if (gnuplot) expected.push_back("residual_vectors_CAM1.png");
  expected.push_back("residuals.csv");
  EXPECT_EQ(files, expected);
  // Four solvers' lines, the files written, the plot files written.
  EXPECT_EQ(std::count(cal.out.begin(), cal.out.end(), '\n'), 4 + 2) << cal.out;
  const std::string report = ReadFile(dir_ + "/cal/report.md");
  EXPECT_NE(report.find("Error against the truth"), std::string::npos);
  EXPECT_NE(report.find("RECONSTRUCTION"), std::string::npos);
  EXPECT_NE(cal.out.find("CAM1 ceres: t1 "), std::string::npos) << cal.out;
}

TEST_F(CalibrateAppTest, ACameraWithInteriorOrientationGetsItsPlots) {
  const CommandResult sim = RunBoresight(
      "simulate --seed=3 --resolution_m=50 --pixel_m=5.5e-6 --marker_grid=6 "
      "--marker_grid_side_m=200000 --marker_relief_m=500 --n_images=5 "
      "--pitch_from_deg=15 "
      "--pitch_to_deg=-15 --sigma_interior=2,2,0.01,0.01,0,1e-4,1e-4 "
      "--distortion=-0.05,0,0,0,0 --out=" +
      dir_ + "/set");
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  const CommandResult cal =
      RunBoresight("calibrate --dataset=" + dir_ + "/set --out=" + dir_ + "/cal");
  ASSERT_EQ(cal.exit_code, 0) << cal.err;
  for (const char* f : {"distortion_CAM1.dat", "distortion_CAM1.gp", "residuals_CAM1.dat",
                        "residuals_CAM1.gp"})
    EXPECT_TRUE(fs::exists(dir_ + "/cal/" + f)) << f;
  const std::string report = ReadFile(dir_ + "/cal/report.md");
  const bool gnuplot = std::system("command -v gnuplot >/dev/null 2>&1") == 0;
  EXPECT_EQ(fs::exists(dir_ + "/cal/distortion_CAM1.png"), gnuplot);
  EXPECT_EQ(fs::exists(dir_ + "/cal/residuals_CAM1.png"), gnuplot);
  EXPECT_NE(
      report.find(gnuplot ? "Plots: `distortion_CAM1.png`, the calibrated distortion"
                          : "Plots (gnuplot was not found"),
      std::string::npos)
      << report;
  EXPECT_NE(cal.out.find("distortion_CAM1.dat,distortion_CAM1.gp"), std::string::npos)
      << cal.out;
}

TEST_F(CalibrateAppTest, UsageErrorsExitTwoAndLeaveNothing) {
  const std::string set = kSource + "/data/examples/table1";
  for (const std::string& args :
       {"calibrate --dataset=" + set + " --solver=newton --out=" + dir_ + "/x",
        "calibrate --solver=ceres --out=" + dir_ + "/x",
        "calibrate --dataset=" + set + " --robust=tukey --out=" + dir_ + "/x",
        "calibrate --dataset=" + set + " --iterations=0 --out=" + dir_ + "/x",
        "calibrate --dataset=" + set + " --hold=t4 --out=" + dir_ + "/x",
        "calibrate --dataset=" + set + " --pitches_deg=1 --out=" + dir_ + "/x",
        "calibrate --dataset=" + set + " --no_such_flag=1 --out=" + dir_ + "/x"}) {
    const CommandResult r = RunBoresight(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find("boresight calibrate: "), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir_ + "/x")) << args;
  }
  // An existing output directory is refused, not overwritten.
  fs::create_directory(dir_ + "/exists");
  const CommandResult r =
      RunBoresight("calibrate --dataset=" + set + " --out=" + dir_ + "/exists");
  EXPECT_EQ(r.exit_code, 2) << r.err;
}

TEST_F(CalibrateAppTest, UnobservableAngleIsRefusedOrHeld) {
  const CommandResult sim = RunBoresight(
      "simulate --flagfile=" + kSource +
      "/data/experiments/table1.flags --n_markers=1 --pointing_error_m=0 --out=" + dir_ +
      "/one");
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  const CommandResult refused =
      RunBoresight("calibrate --dataset=" + dir_ + "/one --out=" + dir_ + "/refused");
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.err.find("t3 unobservable"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(dir_ + "/refused"));
  const CommandResult held = RunBoresight("calibrate --dataset=" + dir_ +
                                          "/one --hold_unobservable --solver=all --out=" +
                                          dir_ + "/held");
  ASSERT_EQ(held.exit_code, 0) << held.err;
  const std::string csv = ReadFile(dir_ + "/held/calibration.csv");
  // t3 and its sd are empty fields for every solver: "t1,t2,," then sds.
  EXPECT_NE(csv.find("CAM1,ceres,"), std::string::npos);
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);  // header
  int rows = 0;
  while (std::getline(lines, line)) {
    ++rows;
    std::vector<std::string> f;
    std::stringstream fields(line);
    std::string x;
    while (std::getline(fields, x, ',')) f.push_back(x);
    ASSERT_GT(f.size(), 8u) << line;
    EXPECT_FALSE(f[2].empty()) << line;
    EXPECT_TRUE(f[4].empty()) << line;  // t3_arcsec
    EXPECT_TRUE(f[7].empty()) << line;  // sd3_arcsec
  }
  EXPECT_EQ(rows, 4);
}

}  // namespace
}  // namespace boresight::testing
