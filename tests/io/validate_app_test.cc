// `boresight validate` as a user runs it: exit codes 0 / 1 / 2, the one-line error on
// stderr starting with the file's path, the summary on stdout.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <string>

#include "tests/io/test_dirs.h"

namespace boresight::io {
namespace {
using testing::ReadWholeFile;
using testing::ScratchDir;

struct AppRun {
  int exit_code = -1;
  std::string out, err;
};

AppRun RunBoresight(const std::string& args, const ScratchDir& scratch) {
  const std::string out = scratch.path() + "/stdout", err = scratch.path() + "/stderr";
  const std::string command = std::string(BORESIGHT_BINARY) + " " + args + " >" + out +
                              " 2>" + err;
  const int status = std::system(command.c_str());
  AppRun run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = ReadWholeFile(out);
  run.err = ReadWholeFile(err);
  return run;
}

TEST(ValidateAppTest, GoodSetPrintsASummary) {
  ScratchDir scratch("app_good");
  const AppRun run = RunBoresight("validate --dataset=" + testing::DataDir() + "/good", scratch);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err, "");
  EXPECT_NE(run.out.find("images: 4"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("off-nadir angle: 0.000 to 2.500 deg"), std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("points seen in fewer than two images: 2 (O1, O2)"),
            std::string::npos)
      << run.out;
}

TEST(ValidateAppTest, BadSetExitsOneWithOneLine) {
  ScratchDir scratch("app_bad");
  const std::string dir = scratch.path() + "/set";
  testing::MakeOverlaySet(testing::DataDir() + "/bad/negative_sigma", dir);
  const AppRun run = RunBoresight("validate --dataset=" + dir, scratch);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err, dir + "/images.csv:7: column sigma_pos_m: expected a number > 0, "
                           "found '-2'\n");
}

TEST(ValidateAppTest, MissingDatasetIsAUsageError) {
  ScratchDir scratch("app_usage");
  const AppRun run = RunBoresight("validate", scratch);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err, "boresight validate: missing --dataset=DIR\n");
}

}  // namespace
}  // namespace boresight::io
