// --out at its limits through the real executable (issue 12 class 7): a name of 255 bytes
// (NAME_MAX) is written although its temporary's "<name>.tmp-<pid>" would not fit, and an
// --out inside --dataset is refused however it is spelled (here through a symbolic link).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "app_test_util.h"

namespace boresight::testing {
namespace {

namespace fs = std::filesystem;
const std::string kSource = BORESIGHT_SOURCE_DIR;

class OutPathAppTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = MakeTempDir("out_path"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string dir_;
};

TEST_F(OutPathAppTest, ANameOf255BytesIsWritten) {
  const CommandResult sim =
      RunBoresight("simulate --flagfile=" + kSource +
                   "/data/experiments/table1.flags --seed=1 --out=" + dir_ + "/set");
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  const std::string out = dir_ + "/" + std::string(255, 'c');
  const CommandResult r =
      RunBoresight("calibrate --dataset=" + dir_ + "/set --out=" + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out + "/calibration.csv"));
  // The set and the output only: the shortened temporary was renamed, not left.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 2);
}

TEST_F(OutPathAppTest, AnOutThroughALinkIntoTheDatasetIsRefused) {
  fs::copy(kSource + "/tests/data/good", dir_ + "/set", fs::copy_options::recursive);
  fs::create_directory_symlink(dir_ + "/set/truth", dir_ + "/link");
  const CommandResult r =
      RunBoresight("calibrate --dataset=" + dir_ + "/set --out=" + dir_ + "/link/run");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "boresight calibrate: --out: expected a path outside the dataset " +
                       dir_ + "/set, found " + dir_ +
                       "/link/run (inside it: writing there would change the set)\n");
  EXPECT_FALSE(fs::exists(dir_ + "/set/truth/run"));
  // The dataset named through a link, the --out by its real path: the same refusal.
  const CommandResult r2 =
      RunBoresight("calibrate --dataset=" + dir_ + "/link/.. --out=" + dir_ + "/set/run");
  EXPECT_EQ(r2.exit_code, 2) << r2.err;
}

}  // namespace
}  // namespace boresight::testing
