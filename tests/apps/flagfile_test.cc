// Flagfiles as main.cc reads them, through the real executable: every bundled
// data/experiments flagfile is accepted (comments, blank lines, experiment flags in a
// simulate flagfile); a nested --flagfile is read in place, relative to its own folder,
// and later flags override earlier ones as with gflags; CRLF and trailing blanks are
// tolerated. The failures are cases of tests/data/bad_cli.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "app_test_util.h"
#include "boresight/version.h"

namespace boresight::testing {
namespace {

namespace fs = std::filesystem;
const std::string kSource = BORESIGHT_SOURCE_DIR;
const std::string kTable1 = kSource + "/data/experiments/table1.flags";

class FlagfileTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = MakeTempDir("flagfile"); }
  void TearDown() override { fs::remove_all(dir_); }
  void Write(const std::string& rel, const std::string& text) {
    fs::create_directories(fs::path(dir_ + "/" + rel).parent_path());
    std::ofstream(dir_ + "/" + rel, std::ios::binary) << text;
  }
  // simulate's summary line of the points, e.g. "points: 3 (3 control, ...".
  std::string Points(const std::string& flags, const std::string& out) {
    const CommandResult r = RunBoresight("simulate " + flags + " --out=" + dir_ + "/" + out);
    EXPECT_EQ(r.exit_code, 0) << flags << "\n" << r.err;
    const size_t at = r.out.find("\npoints: ");
    return at == std::string::npos ? "" : r.out.substr(at + 9, r.out.find(' ', at + 9) - at - 9);
  }
  std::string dir_;
};

TEST_F(FlagfileTest, EveryBundledFlagfileIsAcceptedBySimulateAndPlan) {
  for (int t = 1; t <= 4; ++t) {
    const std::string flags =
        "--flagfile=" + kSource + "/data/experiments/table" + std::to_string(t) + ".flags";
    const CommandResult sim =
        RunBoresight("simulate " + flags + " --out=" + dir_ + "/t" + std::to_string(t));
    EXPECT_EQ(sim.exit_code, 0) << flags << "\n" << sim.err;
    if (t > 2) continue;  // tables 3 and 4 are geo-referencing: plan wants more flags
    const CommandResult plan = RunBoresight("plan " + flags + " --draws=1");
    EXPECT_EQ(plan.exit_code, 0) << flags << "\n" << plan.err;
  }
}

TEST_F(FlagfileTest, NestedFlagfileRelativeToItsFolderAndOrderOfOverrides) {
  Write("scenario/three.flags",
        "# Table 1 with three markers.\n--flagfile=" + kTable1 + "\n\n--n_markers=3\n");
  Write("outer.flags", "  # relative to this file's folder, not the working directory\n"
                       "--flagfile=scenario/three.flags\n");
  const std::string outer = "--flagfile=" + dir_ + "/outer.flags";
  EXPECT_EQ(Points(outer, "a"), "3");
  EXPECT_EQ(Points(outer + " --n_markers=4", "b"), "4");  // later on the command line wins
  EXPECT_EQ(Points("--n_markers=4 " + outer, "c"), "3");  // the flagfile's later flag wins
}

TEST_F(FlagfileTest, CrlfAndTrailingBlanksAreNotPartOfTheValue) {
  Write("crlf.flags", "# written on Windows\r\n--flagfile=" + kTable1 +
                          "\r\n--n_markers=3  \r\n\t--pass=descending\t\r\n");
  EXPECT_EQ(Points("--flagfile=" + dir_ + "/crlf.flags", "a"), "3");
}

TEST_F(FlagfileTest, ExperimentFindsTheRowsOfTheNestedTableFlagfile) {
  // gflags leaves --flagfile at the last file read: here table1.flags, whose table1.rows
  // names the rows.
  Write("mine.flags", "# Table 1, fewer runs\n--flagfile=" + kTable1 + "\n--runs=1\n");
  const CommandResult r = RunBoresight("experiment --flagfile=" + dir_ +
                                       "/mine.flags --only_rows=1 --out=" + dir_ + "/e");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ + "/e/table.md"));
}

// Every spelling of help gets the command's own help on stdout and exit 0, not gflags'
// list of every library's flags with exit 1.
TEST(HelpTest, EverySpellingGivesTheCommandsHelp) {
  for (const char* h : {"--help", "-help", "--help=true", "--helpshort", "--helpfull", "-h"}) {
    const CommandResult r = RunBoresight(std::string("simulate ") + h);
    EXPECT_EQ(r.exit_code, 0) << h << ": " << r.err;
    EXPECT_EQ(r.out.rfind("usage: boresight simulate", 0), 0u) << h << ": " << r.out;
  }
}

// `boresight --version`, and --version after a command: the project(VERSION) line on
// stdout and exit 0, not gflags' own version text.
TEST(VersionTest, PrintsTheProjectVersion) {
  for (const char* args : {"--version", "-version", "simulate --version",
                           "calibrate --version=true"}) {
    const CommandResult r = RunBoresight(args);
    EXPECT_EQ(r.exit_code, 0) << args << ": " << r.err;
    EXPECT_EQ(r.out, "boresight " BORESIGHT_VERSION "\n") << args;
    EXPECT_EQ(r.err, "") << args;
  }
}

}  // namespace
}  // namespace boresight::testing
