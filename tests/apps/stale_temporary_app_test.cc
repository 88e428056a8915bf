// A run killed outright (SIGKILL) leaves its temporary OUT.tmp-<pid>; the next run with
// the same --out removes it when that process is gone and names it on stderr, and keeps
// the temporary of a live process and everything that only resembles one (other names,
// a symbolic link, a plain file). Through the real executable: simulate writes a
// directory, camera --from_opencv one file (io::WriteNewFile).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app_test_util.h"

namespace boresight::testing {
namespace {

namespace fs = std::filesystem;
const std::string kSource = BORESIGHT_SOURCE_DIR;

// The pid of a child that has exited and been reaped: no process has it (until the
// kernel hands it out again, which takes a full turn of the pid space).
pid_t DeadPid() {
  const pid_t pid = fork();
  if (pid == 0) _exit(0);
  int status = 0;
  waitpid(pid, &status, 0);
  return pid;
}

void WriteFile(const std::string& path, const std::string& content) {
  std::ofstream(path) << content;
}

// The lines of `text` that contain `what`.
std::vector<std::string> LinesWith(const std::string& text, const std::string& what) {
  std::vector<std::string> lines;
  size_t from = 0;
  while (from < text.size()) {
    size_t end = text.find('\n', from);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(from, end - from);
    if (line.find(what) != std::string::npos) lines.push_back(line);
    from = end + 1;
  }
  return lines;
}

class StaleTemporaryAppTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = MakeTempDir("stale"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string dir_;
};

TEST_F(StaleTemporaryAppTest, RemovesTheTemporaryOfAGoneRunOnly) {
  const std::string out = dir_ + "/out";
  const pid_t dead = DeadPid(), dead_link = DeadPid(), dead_file = DeadPid();
  // What a SIGKILLed simulate leaves: files and truth/, here with a link out of it.
  const std::string stale = out + ".tmp-" + std::to_string(dead);
  fs::create_directories(stale + "/truth");
  WriteFile(stale + "/camera.csv", "partial");
  WriteFile(stale + "/truth/points.csv", "partial");
  fs::create_directories(dir_ + "/keep");
  WriteFile(dir_ + "/keep/precious.txt", "precious");
  fs::create_directory_symlink(dir_ + "/keep", stale + "/link");
  // The temporary of a live process (this test's), and lookalikes that are not ours.
  const std::vector<std::string> kept = {
      out + ".tmp-" + std::to_string(getpid()),
      out + ".tmp-0" + std::to_string(dead),       // not how a pid is written
      out + ".tmp-" + std::to_string(dead) + "x",  // more than the pid
      out + ".tmp-",                               // no pid
      out + "x.tmp-" + std::to_string(dead),       // another output's name
      out + ".tmp-" + std::to_string(dead_file),   // a file, not a directory
      out + ".tmp-" + std::to_string(dead_link)};  // a link to a directory
  for (size_t i = 0; i + 2 < kept.size(); ++i) {
    fs::create_directory(kept[i]);
    WriteFile(kept[i] + "/a.csv", "keep");
  }
  WriteFile(kept[kept.size() - 2], "keep");
  fs::create_directory_symlink(dir_ + "/keep", kept.back());

  const CommandResult r =
      RunBoresight("simulate --flagfile=" + kSource +
                   "/data/experiments/table1.flags --seed=1 --out=" + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(fs::symlink_status(stale))) << stale << " was not removed";
  EXPECT_TRUE(fs::is_directory(out));
  // One line, naming the removed path and only it.
  const std::vector<std::string> lines = LinesWith(r.err, "stale");
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_EQ(lines[0],
            "boresight: removed stale temporary output of runs that are gone: " + stale +
                " (pid " + std::to_string(dead) + ")");
  for (const std::string& path : kept)
    EXPECT_TRUE(fs::exists(fs::symlink_status(path))) << path << " was removed";
  EXPECT_EQ(ReadFile(dir_ + "/keep/precious.txt"), "precious")
      << "the link inside the stale temporary was followed";
  EXPECT_TRUE(fs::is_symlink(kept.back()));
}

TEST_F(StaleTemporaryAppTest, RemovesTheTemporaryOfAGoneFileWrite) {
  // camera --out=FILE writes through FILE.tmp-<pid>/FILE (io::WriteNewFile).
  const std::string out = dir_ + "/camera.csv";
  const pid_t dead = DeadPid();
  const std::string stale = out + ".tmp-" + std::to_string(dead);
  fs::create_directory(stale);
  WriteFile(stale + "/camera.csv", "partial");
  const CommandResult r =
      RunBoresight("camera --from_opencv=" + kSource +
                   "/tests/data/opencv/calibration.yaml --pixel_m=3.45e-6 --out=" + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(fs::symlink_status(stale)));
  EXPECT_FALSE(ReadFile(out).empty());
  EXPECT_EQ(r.err, "boresight: removed stale temporary output of runs that are gone: " +
                       stale + " (pid " + std::to_string(dead) + ")\n");
  // Nothing is left beside the file: the run's own temporary is gone too.
  int entries = 0;
  for (const auto& entry : fs::directory_iterator(dir_)) {
    (void)entry;
    ++entries;
  }
  EXPECT_EQ(entries, 1);
}

TEST_F(StaleTemporaryAppTest, SaysNothingWhenThereIsNothingStale) {
  const CommandResult r =
      RunBoresight("simulate --flagfile=" + kSource +
                   "/data/experiments/table1.flags --seed=1 --out=" + dir_ + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
}

}  // namespace
}  // namespace boresight::testing
