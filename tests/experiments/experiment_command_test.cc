// End-to-end checks of `boresight experiment` and `boresight merge` on a few runs of
// Table 1: the outputs are byte-identical for 1 and 2 threads, and three shards merged
// equal the unsharded experiment; a wrong shard set is refused (exit 1).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include "boresight/version.h"
#include "command_test_util.h"

namespace {

namespace fs = std::filesystem;

std::string Dir(const std::string& name) {
  return boresight::testing::ScratchPath("experiment_test", name);
}
using boresight::testing::RunBoresight;
std::string Read(const std::string& path) { return boresight::testing::ReadWhole(path); }

std::string Experiment(const std::string& extra) {
  return std::string("experiment --flagfile=") + BORESIGHT_SOURCE_DIR +
         "/data/experiments/table1.flags --runs=7 --only_rows=1,60A,60A-p1200 "
         "--progress=never " + extra;
}

void ExpectSameResults(const std::string& a, const std::string& b) {
  for (const char* f : {"runs.csv", "summary.csv", "table.md", "t3_sd.dat"}) {
    const std::string x = Read(a + "/" + f), y = Read(b + "/" + f);
    EXPECT_FALSE(x.empty()) << a << "/" << f;
    EXPECT_EQ(x, y) << f << " differs between " << a << " and " << b;
  }
}

TEST(ExperimentCommandTest, ThreadCountDoesNotChangeResults) {
  ASSERT_EQ(RunBoresight(Experiment("--threads=1 --out=" + Dir("t1"))), 0);
  ASSERT_EQ(RunBoresight(Experiment("--threads=2 --out=" + Dir("t2"))), 0);
  ExpectSameResults(Dir("t1"), Dir("t2"));
  const std::string json = Read(Dir("t1") + "/experiment.json");
  EXPECT_NE(json.find("\"seed\": 1"), std::string::npos);
  // The build's project(VERSION), as `boresight --version` prints it.
  EXPECT_NE(json.find("\"version\": \"boresight " BORESIGHT_VERSION "\""), std::string::npos)
      << json.substr(0, 300);
}

TEST(ExperimentCommandTest, MergedShardsEqualTheUnshardedRun) {
  ASSERT_EQ(RunBoresight(Experiment("--threads=2 --out=" + Dir("whole"))), 0);
  for (int k = 1; k <= 3; ++k) {
    // Built with +=, not "s" + to_string(k): GCC 12 reports a -Wrestrict false positive.
    std::string shard_dir = "s";
    shard_dir += std::to_string(k);
    std::string args = "--threads=1 --shard=";
    args += std::to_string(k) + "/3 --out=" + Dir(shard_dir);
    ASSERT_EQ(RunBoresight(Experiment(args)), 0);
  }
  ASSERT_EQ(RunBoresight("merge --inputs=" + Dir("s3") + "," + Dir("s1") + "," + Dir("s2") +
                " --out=" + Dir("merged")),
            0);
  ExpectSameResults(Dir("whole"), Dir("merged"));
  // A missing shard or a shard given twice is bad data, and leaves no output.
  EXPECT_EQ(RunBoresight("merge --inputs=" + Dir("s1") + "," + Dir("s2") + " --out=" + Dir("bad1")), 1);
  EXPECT_EQ(RunBoresight("merge --inputs=" + Dir("s1") + "," + Dir("s1") + "," + Dir("s2") +
                " --out=" + Dir("bad2")),
            1);
  EXPECT_FALSE(fs::exists(Dir("bad1")));
  EXPECT_FALSE(fs::exists(Dir("bad2")));
}

TEST(ExperimentCommandTest, UsageAndDataErrors) {
  EXPECT_EQ(RunBoresight(Experiment("--shard=4/3 --out=" + Dir("u1"))), 2);
  EXPECT_EQ(RunBoresight(Experiment("--error_source=only:cosmic --out=" + Dir("u2"))), 2);
  EXPECT_EQ(RunBoresight(Experiment("--iterations=3 --out=" + Dir("u3"))), 2);  // N_L is per row
  const std::string rows = Dir("bad.rows");
  std::ofstream(rows) << "1 1 --no_such_flag=3\n60A 60\n60A-p1200 60\n";
  EXPECT_EQ(RunBoresight(Experiment("--rows=" + rows + " --out=" + Dir("u4"))), 1);
  EXPECT_FALSE(fs::exists(Dir("u4")));
}

TEST(ExperimentCommandTest, ErrorBudgetAndPlanRun) {
  ASSERT_EQ(RunBoresight(Experiment("--error_source=only:star --out=" + Dir("budget"))), 0);
  EXPECT_NE(Read(Dir("budget") + "/table.md").find("only:star"), std::string::npos);
  EXPECT_EQ(RunBoresight(std::string("plan --flagfile=") + BORESIGHT_SOURCE_DIR +
                "/data/experiments/table1.flags --draws=2 --sweep=marker_separation_m:2800,7000"),
            0);
  EXPECT_EQ(RunBoresight(std::string("plan --flagfile=") + BORESIGHT_SOURCE_DIR +
                "/data/experiments/table1.flags --sweep=no_such_flag:1"),
            2);
}

// The calibration field (interior orientation estimated): the interior columns of
// runs.csv are read back by merge (two shards merged equal the whole), table.md has the
// interior section, and plan gives the interior bound from the same flagfile.
TEST(ExperimentCommandTest, CalibrationFieldShardsMergeWithTheirInteriorColumns) {
  const std::string base = std::string("experiment --flagfile=") + BORESIGHT_SOURCE_DIR +
                           "/data/experiments/calibration-field.flags --runs=4 "
                           "--only_rows=markers-4x4 --progress=never ";
  ASSERT_EQ(RunBoresight(base + "--threads=2 --out=" + Dir("field")), 0);
  ASSERT_EQ(RunBoresight(base + "--threads=1 --shard=1/2 --out=" + Dir("field1")), 0);
  ASSERT_EQ(RunBoresight(base + "--threads=1 --shard=2/2 --out=" + Dir("field2")), 0);
  ASSERT_EQ(RunBoresight("merge --inputs=" + Dir("field2") + "," + Dir("field1") +
                         " --out=" + Dir("field_merged")),
            0);
  ExpectSameResults(Dir("field"), Dir("field_merged"));
  const std::string runs = Read(Dir("field") + "/runs.csv");
  EXPECT_NE(runs.find("ceres_e_cx_px"), std::string::npos);
  const std::string table = Read(Dir("field") + "/table.md");
  EXPECT_NE(table.find("### Interior orientation (Ceres)"), std::string::npos);
  EXPECT_NE(table.find("| markers-4x4 | 4 |"), std::string::npos) << table;
  EXPECT_EQ(RunBoresight(std::string("plan --flagfile=") + BORESIGHT_SOURCE_DIR +
                         "/data/experiments/calibration-field.flags --draws=1 "
                         "--row=markers-4x4 --out=" + Dir("field_plan")),
            0);
  EXPECT_NE(Read(Dir("field_plan") + "/plan.md").find("| sd cx | sd cy | sd k1 |"),
            std::string::npos);
}

}  // namespace
