// The clock offset through the real executable: Table 1's two telemetry images with GPS
// sigmas of 10 km cannot tell a 1 ms-prior clock (ba/calib/clock_observability.h), so
// calibrate refuses in one line naming the figure (exit 1, nothing written), and with
// --hold_unobservable holds it at camera.csv's offset, says so on stderr and in the
// report, and writes no clock sd; a Table 2 pass with 2 m GPS reports dt's figures.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "app_test_util.h"

namespace boresight::testing {
namespace {

namespace fs = std::filesystem;
const std::string kSource = BORESIGHT_SOURCE_DIR;

class ClockAppTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = MakeTempDir("clock"); }
  void TearDown() override { fs::remove_all(dir_); }
  void Simulate(const std::string& flags) {
    // The flagfile first: what follows it overrides its values.
    const CommandResult sim = RunBoresight(
        "simulate " + flags + " --telemetry --pointing_error_m=0 --clock_offset_true_s=0.005 "
        "--seed=2 --out=" + dir_ + "/set");
    ASSERT_EQ(sim.exit_code, 0) << sim.err;
  }
  std::string dir_;
};

TEST_F(ClockAppTest, AClockTheDataCannotTellIsRefusedOrHeld) {
  ASSERT_NO_FATAL_FAILURE(
      Simulate("--flagfile=" + kSource + "/data/experiments/table1.flags --sigma_gps_m=1e4 "
               "--sigma_time_offset_s=0.001"));
  const CommandResult refused =
      RunBoresight("calibrate --dataset=" + dir_ + "/set --out=" + dir_ + "/cal");
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_EQ(std::count(refused.err.begin(), refused.err.end(), '\n'), 1) << refused.err;
  EXPECT_EQ(refused.err.rfind("boresight calibrate: camera 'CAM1': clock offset dt "
                              "unobservable: its sd from the data alone would be ",
                              0),
            0u)
      << refused.err;
  // The figure docs/telemetry.md quotes.
  EXPECT_NE(refused.err.find("would be 233 ms, above its prior sd 1 ms"), std::string::npos)
      << refused.err;
  EXPECT_FALSE(fs::exists(dir_ + "/cal"));
  const CommandResult held = RunBoresight("calibrate --dataset=" + dir_ +
                                          "/set --hold_unobservable --out=" + dir_ + "/cal");
  ASSERT_EQ(held.exit_code, 0) << held.err;
  EXPECT_NE(held.err.find("held at camera.csv's time_offset_s (--hold_unobservable)"),
            std::string::npos)
      << held.err;
  EXPECT_EQ(held.out.find(" clock "), std::string::npos) << held.out;
  const std::string report = ReadFile(dir_ + "/cal/report.md");
  EXPECT_NE(report.find("- CAM1: clock offset held at camera.csv's time_offset_s (0.000000 "
                        "ms) by every solver."),
            std::string::npos)
      << report;
}

TEST_F(ClockAppTest, TheReportGivesTheClocksFigures) {
  ASSERT_NO_FATAL_FAILURE(Simulate("--flagfile=" + kSource +
                                   "/data/experiments/table2.flags --sigma_time_offset_s=0.02"));
  const CommandResult cal =
      RunBoresight("calibrate --dataset=" + dir_ + "/set --out=" + dir_ + "/cal");
  ASSERT_EQ(cal.exit_code, 0) << cal.err;
  const std::string report = ReadFile(dir_ + "/cal/report.md");
  const size_t at = report.find("- camera 'CAM1': clock offset dt: sd ");
  ASSERT_NE(at, std::string::npos) << report;
  const std::string line = report.substr(at, report.find('\n', at) - at);
  EXPECT_NE(line.find(" with its prior of 20 ms, "), std::string::npos) << line;
  EXPECT_NE(line.find(" from the data alone; correlation with t1 "), std::string::npos)
      << line;
  EXPECT_NE(line.find("; with the GPS along-track correction of image '"), std::string::npos)
      << line;
  EXPECT_NE(line.find("(the largest of 12 images)."), std::string::npos) << line;
  EXPECT_NE(cal.out.find(" clock "), std::string::npos) << cal.out;
}

}  // namespace
}  // namespace boresight::testing
