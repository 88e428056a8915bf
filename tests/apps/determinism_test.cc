// Determinism: the same flags and seed give byte-identical files, run after run (DESIGN
// rule 7: run k uses the stream (seed, k); no wall times in files). Thread-count
// invariance of series is tested in tests/experiments, adjust's here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "app_test_util.h"

namespace boresight::testing {
namespace {

namespace fs = std::filesystem;
const std::string kSource = BORESIGHT_SOURCE_DIR;

// Every regular file under `dir`, by relative path, with its bytes.
std::vector<std::pair<std::string, std::string>> Files(const std::string& dir) {
  std::vector<std::pair<std::string, std::string>> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file())
      files.emplace_back(fs::relative(e.path(), dir).string(), ReadFile(e.path().string()));
  std::sort(files.begin(), files.end());
  return files;
}

TEST(DeterminismTest, SimulateAndCalibrateAreByteIdenticalRunAfterRun) {
  const std::string dir = MakeTempDir("det");
  const std::string flags = "--flagfile=" + kSource + "/data/experiments/table2.flags --seed=77";
  ASSERT_EQ(RunBoresight("simulate " + flags + " --out=" + dir + "/a").exit_code, 0);
  ASSERT_EQ(RunBoresight("simulate " + flags + " --out=" + dir + "/b").exit_code, 0);
  EXPECT_EQ(Files(dir + "/a"), Files(dir + "/b"));
  std::vector<std::vector<std::pair<std::string, std::string>>> outputs;
  for (int repeat = 0; repeat < 3; ++repeat) {
    const std::string out = dir + "/cal" + std::to_string(outputs.size());
    const CommandResult r =
        RunBoresight("calibrate --dataset=" + dir + "/a --solver=all --out=" + out);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    outputs.push_back(Files(out));
  }
  // The four files, residual_vectors_CAM1.{dat,gp} and angles_CAM1.{dat,gp}, and their
  // PNGs with gnuplot (whose pngcairo output is byte-identical too).
  const bool gnuplot = std::system("command -v gnuplot >/dev/null 2>&1") == 0;
  ASSERT_EQ(outputs[0].size(), gnuplot ? 10u : 8u);
  for (size_t i = 1; i < outputs.size(); ++i) EXPECT_EQ(outputs[i], outputs[0]) << "run " << i;
  fs::remove_all(dir);
}

// adjust's threads (the batched step, the Schur covariance, the points' record) cut the
// work into fixed pieces summed in a fixed order, so its files depend neither on
// scheduling nor on --threads (Ceres' multi-threaded sums would); timings go to stdout
// only. Three runs on all cores, then one on one thread.
TEST(DeterminismTest, AdjustIsByteIdenticalRunAfterRunAndOnOneThread) {
  const std::string dir = MakeTempDir("det-adjust");
  std::vector<std::vector<std::pair<std::string, std::string>>> outputs;
  for (int repeat = 0; repeat < 4; ++repeat) {
    const std::string out = dir + "/adj" + std::to_string(repeat);
    const CommandResult r = RunBoresight(
        "adjust --dataset=" + kSource + "/data/examples/campaign --out=" + out +
        (repeat == 3 ? " --threads=1" : " --threads=2"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    outputs.push_back(Files(out));
  }
  // calibration, points, objects, residuals, report, objects.gpkg, rpc/ (two images).
  ASSERT_EQ(outputs[0].size(), 8u);
  for (size_t i = 1; i < outputs.size(); ++i) EXPECT_EQ(outputs[i], outputs[0]) << "run " << i;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace boresight::testing
