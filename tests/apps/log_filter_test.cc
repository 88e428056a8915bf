// The stderr log filter (issue 12 class 6): Ceres' own log lines ("Terminating: ...",
// "Linear solver failure ...") stay off stderr unless -v or --minloglevel=0 asks for
// detail, while the tool's own warnings print as glog prints them. The Ceres lines are
// made here with Ceres' own source file name, as its LOG statements give it.
#include "apps/log_filter.h"

#include <gflags/gflags.h>
#include <glog/logging.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "app_test_util.h"

namespace boresight::testing {
namespace {

const std::string kSource = BORESIGHT_SOURCE_DIR;

TEST(LogFilterTest, TellsCeresSourcesFromOurs) {
  EXPECT_TRUE(app::IsCeresSource("./internal/ceres/trust_region_minimizer.cc"));
  EXPECT_TRUE(app::IsCeresSource("/usr/include/ceres/internal/autodiff.h"));
  EXPECT_TRUE(app::IsCeresSource("ceres/problem.cc"));
  EXPECT_FALSE(app::IsCeresSource("/work/boresight/ba/estimation/solve.cc"));
  EXPECT_FALSE(app::IsCeresSource("apps/cmd_georef.cc"));
  EXPECT_FALSE(app::IsCeresSource("ba/estimation/ceres_options.cc"));
}

// Logs one Ceres warning and one of ours; what reached stderr.
std::string LogBoth() {
  ::testing::internal::CaptureStderr();
  google::LogMessage("./internal/ceres/levenberg_marquardt_strategy.cc", 123,
                     google::GLOG_WARNING)
          .stream()
      << "Linear solver failure. Failed to compute a finite step.";
  LOG(WARNING) << "2 warning(s), see report.md";
  return ::testing::internal::GetCapturedStderr();
}

TEST(LogFilterTest, CeresLinesOnlyOnRequest) {
  if (!google::IsGoogleLoggingInitialized()) google::InitGoogleLogging("log_filter_test");
  FLAGS_logtostderr = false;
  FLAGS_minloglevel = 1;
  app::InstallStderrLogFilter();
  const std::string quiet = LogBoth();
  EXPECT_EQ(quiet.find("Linear solver failure"), std::string::npos) << quiet;
  EXPECT_NE(quiet.find("log_filter_test.cc:"), std::string::npos) << quiet;
  EXPECT_NE(quiet.find("] 2 warning(s), see report.md\n"), std::string::npos) << quiet;
  FLAGS_minloglevel = 0;
  const std::string detail = LogBoth();
  FLAGS_minloglevel = 1;
  EXPECT_NE(detail.find("levenberg_marquardt_strategy.cc:123] Linear solver failure"),
            std::string::npos)
      << detail;
  FLAGS_v = 1;
  const std::string verbose = LogBoth();
  FLAGS_v = 0;
  EXPECT_NE(verbose.find("Linear solver failure"), std::string::npos) << verbose;
}

// Through the executable: the tool's own warning line (a count, report.md has them; here
// the row of a camera the set lacks) still reaches stderr with the filter in place.
TEST(LogFilterTest, OwnWarningsStillPrint) {
  const std::string dir = MakeTempDir("log_filter");
  const std::string cal = dir + "/calibration.csv";
  {
    FILE* f = std::fopen(cal.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs(
        "camera_id,solver,t1_arcsec,t2_arcsec,t3_arcsec,focal_m\n"
        "CAM1,ceres,1,2,3,1.5\nCAM2,ceres,1,1,1,0.75\nCAM9,ceres,1,1,1,0.75\n",
        f);
    std::fclose(f);
  }
  const CommandResult r = RunBoresight(
      "georef --dataset=" + kSource +
      "/tests/data/good --method=single --calibration=" + cal + " --out=" + dir + "/out");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("cmd_georef.cc:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("] 1 warning(s), see report.md\n"), std::string::npos) << r.err;
  EXPECT_NE(ReadFile(dir + "/out/report.md").find("camera 'CAM9' is not in the dataset"),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace boresight::testing
