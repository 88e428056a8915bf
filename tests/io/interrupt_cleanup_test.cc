// A SIGTERM while an OutputDir is open removes its temporary directory and exits with
// 128 + 15; one after Commit keeps the output and says it is whole; once the cleanup has
// begun no Commit renames anything; a signal after FinishUninterrupted, or one the
// parent ignored, changes nothing. Each runs in a death-test child so the exit does not
// end the test binary. (tests/apps/interrupt_schedule_test.cc sends them at random.)
#include "io/interrupt_cleanup.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "io/output_dir.h"
#include "io/text_file.h"
#include "tests/io/test_dirs.h"

namespace boresight::io {
namespace {

namespace fs = std::filesystem;
using testing::ReadWholeFile;

// A scratch folder the death-test child finds as well: the threadsafe style runs the
// test body again in a new process, so the name must not depend on getpid() (as
// testing::ScratchDir's does); it comes from the test binary's folder, one per build.
class SharedScratch {
 public:
  explicit SharedScratch(const std::string& name)
      : path_((fs::read_symlink("/proc/self/exe").parent_path() / ("scratch_" + name))
                  .string()) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~SharedScratch() { fs::remove_all(path_); }
  SharedScratch(const SharedScratch&) = delete;
  SharedScratch& operator=(const SharedScratch&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

void OpenWriteAndGetKilled(const std::string& final_dir) {
  InstallInterruptCleanup();
  OutputDir dir;
  std::string error;
  if (!dir.Open(final_dir, &error)) _exit(3);
  if (!WriteTextFile(dir.path() + "/partial.csv", "a,b\n", &error)) _exit(4);
  kill(getpid(), SIGTERM);  // process-directed: taken by the watcher thread
  std::this_thread::sleep_for(std::chrono::seconds(10));
  _exit(5);  // not reached when the watcher works
}

TEST(InterruptCleanupDeathTest, TermRemovesTheTemporaryDirectory) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  SharedScratch scratch("int_term");
  const std::string final_dir = scratch.path() + "/out";
  EXPECT_EXIT(OpenWriteAndGetKilled(final_dir), ::testing::ExitedWithCode(128 + SIGTERM),
              "^boresight: interrupted by signal 15 \\(SIGTERM\\): no output written\n$");
  // Neither the output nor its temporary sibling is left.
  EXPECT_TRUE(fs::is_empty(scratch.path()));
}

void CommitAndGetKilled(const std::string& final_dir) {
  InstallInterruptCleanup();
  OutputDir dir;
  std::string error;
  if (!dir.Open(final_dir, &error)) _exit(3);
  if (!WriteTextFile(dir.path() + "/a.csv", "a\n", &error) ||
      !WriteTextFile(dir.path() + "/report.md", "# r\n", &error))
    _exit(4);
  if (!dir.Commit(&error)) _exit(5);
  kill(getpid(), SIGTERM);
  std::this_thread::sleep_for(std::chrono::seconds(10));
  _exit(6);
}

TEST(InterruptCleanupDeathTest, TermAfterCommitKeepsTheOutputAndSaysItIsWhole) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  SharedScratch scratch("int_whole");
  const std::string final_dir = scratch.path() + "/out";
  EXPECT_EXIT(CommitAndGetKilled(final_dir), ::testing::ExitedWithCode(128 + SIGTERM),
              "^boresight: interrupted by signal 15 \\(SIGTERM\\) after the output was "
              "complete: " +
                  final_dir + " is whole\n$");
  EXPECT_EQ(ReadWholeFile(final_dir + "/a.csv"), "a\n");
  EXPECT_EQ(ReadWholeFile(final_dir + "/report.md"), "# r\n");
  EXPECT_FALSE(fs::exists(final_dir + ".tmp-" + std::to_string(getpid())));
}

void WriteFileAndGetInterrupted(const std::string& file) {
  InstallInterruptCleanup();
  std::string error;
  if (!WriteNewFile(file, "x\n", &error)) _exit(3);
  kill(getpid(), SIGINT);
  std::this_thread::sleep_for(std::chrono::seconds(10));
  _exit(6);
}

TEST(InterruptCleanupDeathTest, IntAfterWriteNewFileSaysTheFileIsWhole) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  SharedScratch scratch("int_file");
  const std::string file = scratch.path() + "/camera.csv";
  EXPECT_EXIT(WriteFileAndGetInterrupted(file), ::testing::ExitedWithCode(128 + SIGINT),
              "^boresight: interrupted by signal 2 \\(SIGINT\\) after the output was "
              "complete: " +
                  file + " is whole\n$");
  EXPECT_EQ(ReadWholeFile(file), "x\n");
}

// Whether stderr is /dev/null now: the watcher's first act once it holds the lock.
bool StderrSilenced() {
  struct stat err, null;
  return fstat(STDERR_FILENO, &err) == 0 && stat("/dev/null", &null) == 0 &&
         S_ISCHR(err.st_mode) && err.st_rdev == null.st_rdev;
}

void InterruptThenCommit(const std::string& final_dir) {
  InstallInterruptCleanup();
  OutputDir dir;
  std::string error;
  if (!dir.Open(final_dir, &error)) _exit(3);
  if (!WriteTextFile(dir.path() + "/a.csv", "a\n", &error)) _exit(4);
  kill(getpid(), SIGINT);
  // Commit only once the watcher has begun: it must then never rename (the old
  // watcher removed the temporary's files while this rename could still happen).
  for (int i = 0; i < 10000 && !StderrSilenced(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  if (!StderrSilenced()) _exit(7);
  dir.Commit(&error);
  _exit(8);  // reached only when Commit did not wait for the watcher
}

TEST(InterruptCleanupDeathTest, CommitAfterTheCleanupBeganNeverRenames) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  SharedScratch scratch("int_commit");
  const std::string final_dir = scratch.path() + "/out";
  EXPECT_EXIT(InterruptThenCommit(final_dir), ::testing::ExitedWithCode(128 + SIGINT),
              "^boresight: interrupted by signal 2 \\(SIGINT\\): no output written\n$");
  EXPECT_TRUE(fs::is_empty(scratch.path()));
}

void FinishThenGetKilled() {
  InstallInterruptCleanup();
  if (FinishUninterrupted(0) != 0) _exit(3);
  kill(getpid(), SIGTERM);
  // Time for the watcher to take the signal (and, were it still armed, to exit 143).
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  _exit(7);
}

TEST(InterruptCleanupDeathTest, SignalAfterFinishUninterruptedChangesNothing) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(FinishThenGetKilled(), ::testing::ExitedWithCode(7), "^$");
}

void IgnoreHangupThenGetOne() {
  signal(SIGHUP, SIG_IGN);  // as nohup starts a program
  InstallInterruptCleanup();
  kill(getpid(), SIGHUP);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  _exit(7);
}

TEST(InterruptCleanupDeathTest, ASignalTheParentIgnoredStaysIgnored) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(IgnoreHangupThenGetOne(), ::testing::ExitedWithCode(7), "^$");
}

}  // namespace
}  // namespace boresight::io
