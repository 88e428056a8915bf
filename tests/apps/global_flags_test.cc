// The first-run surface of the command line (issue 16): --version, the global flags in
// both help texts, and a value written after a space instead of '='.
#include <gtest/gtest.h>

#include <string>

#include "boresight/version.h"
#include "tests/apps/app_test_util.h"

namespace boresight::testing {
namespace {

TEST(GlobalFlagsTest, VersionPrintsTheProjectVersion) {
  const CommandResult r = RunBoresight("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, "boresight " BORESIGHT_VERSION "\n");
}

TEST(GlobalFlagsTest, BothHelpTextsListTheGlobalFlags) {
  for (const std::string args : {"--help", "calibrate --help", "plan --help"}) {
    const CommandResult r = RunBoresight(args);
    EXPECT_EQ(r.exit_code, 0) << args;
    for (const char* flag : {"--flagfile=F", "--minloglevel=N", "-v=N", "--version"})
      EXPECT_NE(r.out.find(flag), std::string::npos)
          << args << " lacks " << flag << r.out;
  }
}

TEST(GlobalFlagsTest, AValueAfterASpaceIsRefusedSayingToWriteEquals) {
  const CommandResult r = RunBoresight("calibrate --solver fuzzy --dataset=nowhere");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(
      r.err,
      "boresight calibrate: --solver: expected --solver=VALUE in one argument, found "
      "'--solver fuzzy' (write --solver=fuzzy)\n");
  EXPECT_EQ(r.out, "");
}

TEST(GlobalFlagsTest, AMissingValueAtTheEndSaysSo) {
  const CommandResult r = RunBoresight("calibrate --dataset=nowhere --solver");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "boresight calibrate: --solver: expected --solver=VALUE, found no value\n");
}

}  // namespace
}  // namespace boresight::testing
