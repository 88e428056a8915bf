// End-to-end checks of the geo-referencing tables (3-4) of `boresight experiment` on a
// few runs: byte-identical outputs for 1 and 2 threads, two shards merged equal the
// unsharded experiment (objects.csv included), the paper's object table is read, and a
// calibration of another camera is refused.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include "command_test_util.h"

namespace {

namespace fs = std::filesystem;

std::string Dir(const std::string& name) {
  return boresight::testing::ScratchPath("georef_experiment_test", name);
}
using boresight::testing::RunBoresight;
std::string Read(const std::string& path) { return boresight::testing::ReadWhole(path); }

// Few runs and rows, and few fuzzy passes, to keep the test to seconds.
std::string Table3(const std::string& extra) {
  return std::string("experiment --flagfile=") + BORESIGHT_SOURCE_DIR +
         "/data/experiments/table3.flags --runs=5 --only_rows=1,A --progress=never " + extra;
}
std::string Table4(const std::string& extra) {
  return std::string("experiment --flagfile=") + BORESIGHT_SOURCE_DIR +
         "/data/experiments/table4.flags --runs=4 --only_rows=1,4 --georef_fuzzy_passes=300 "
         "--progress=never " + extra;
}

void ExpectSameResults(const std::string& a, const std::string& b) {
  for (const char* f :
       {"runs.csv", "objects.csv", "objects_summary.csv", "summary.csv", "table.md"}) {
    const std::string x = Read(a + "/" + f), y = Read(b + "/" + f);
    EXPECT_FALSE(x.empty()) << a << "/" << f;
    EXPECT_EQ(x, y) << f << " differs between " << a << " and " << b;
  }
}

// `make(extra)` run as two shards of `prefix` and merged (inputs in `order`): the merged
// directory must equal `whole`.
void ExpectShardsMergeTo(const std::function<std::string(const std::string&)>& make,
                         const std::string& prefix, const std::string& order,
                         const std::string& whole) {
  for (int k = 1; k <= 2; ++k)
    ASSERT_EQ(RunBoresight(make("--threads=2 --shard=" + std::to_string(k) + "/2 --out=" +
                                Dir(prefix + "-s" + std::to_string(k)))),
              0);
  const std::string first = order == "21" ? "2" : "1", second = order == "21" ? "1" : "2";
  ASSERT_EQ(RunBoresight("merge --inputs=" + Dir(prefix + "-s" + first) + "," +
                         Dir(prefix + "-s" + second) + " --out=" + Dir(prefix + "-merged")),
            0);
  ExpectSameResults(whole, Dir(prefix + "-merged"));
}

size_t Lines(const std::string& text) {
  size_t n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

TEST(GeorefExperimentTest, Table3ThreadsAndShards) {
  ASSERT_EQ(RunBoresight(Table3("--threads=1 --out=" + Dir("t3-1"))), 0);
  ASSERT_EQ(RunBoresight(Table3("--threads=2 --out=" + Dir("t3-2"))), 0);
  ExpectSameResults(Dir("t3-1"), Dir("t3-2"));
  // Header + 2 rows x 5 runs x 16 objects, one solver (multi).
  EXPECT_EQ(Lines(Read(Dir("t3-1") + "/objects.csv")), 1u + 2 * 5 * 16);
  const std::string md = Read(Dir("t3-1") + "/table.md");
  EXPECT_NE(md.find("geo-referencing errors of the objects"), std::string::npos);
  EXPECT_NE(md.find("19.9 - 23.5"), std::string::npos) << "the paper's row 1, sd X";
  EXPECT_NE(md.find("38.8 - ?"), std::string::npos) << "the paper's cut-off cell";
  ExpectShardsMergeTo(Table3, "t3", "21", Dir("t3-1"));  // shards given out of order
}

TEST(GeorefExperimentTest, Table4ThreadsAndShards) {
  ASSERT_EQ(RunBoresight(Table4("--threads=1 --out=" + Dir("t4-1"))), 0);
  ASSERT_EQ(RunBoresight(Table4("--threads=2 --out=" + Dir("t4-2"))), 0);
  ExpectSameResults(Dir("t4-1"), Dir("t4-2"));
  // Two single-image solvers: Ceres and the fuzzy observer.
  EXPECT_EQ(Lines(Read(Dir("t4-1") + "/objects.csv")), 1u + 2 * 4 * 16 * 2);
  EXPECT_NE(Read(Dir("t4-1") + "/table.md").find("single_fuzzy"), std::string::npos);
  ExpectShardsMergeTo(Table4, "t4", "12", Dir("t4-1"));
}

TEST(GeorefExperimentTest, CalibrationOfAnotherCameraIsRefused) {
  // A 1 m calibration camera has another focal length than the 3 m imaging camera.
  const std::string rows = Dir("other-camera.rows");
  std::ofstream(rows) << "1 4 --calibration.flagfile=" << BORESIGHT_SOURCE_DIR
                      << "/data/experiments/table2.flags --calibration.resolution_m=1\n";
  EXPECT_EQ(RunBoresight(Table4("--only_rows= --rows=" + rows + " --out=" + Dir("bad"))), 1);
  EXPECT_FALSE(fs::exists(Dir("bad")));
  const std::string orphan = Dir("orphan.rows");
  std::ofstream(orphan) << "1 4 --calibration.resolution_m=1\n";
  EXPECT_EQ(RunBoresight(Table4("--only_rows= --rows=" + orphan + " --out=" + Dir("bad2"))), 1);
}

}  // namespace
