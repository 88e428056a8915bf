// A SIGTERM while an OutputDir is open removes its temporary directory and exits with
// 128 + 15; run in a death-test child so the exit does not end the test binary.
#include "io/interrupt_cleanup.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "io/output_dir.h"
#include "io/text_file.h"

namespace boresight::io {
namespace {

namespace fs = std::filesystem;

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
  const fs::path base = fs::temp_directory_path() / ("boresight-int-" + std::to_string(getpid()));
  fs::create_directories(base);
  const std::string final_dir = (base / "out").string();
  EXPECT_EXIT(OpenWriteAndGetKilled(final_dir), ::testing::ExitedWithCode(128 + SIGTERM),
              "interrupted by signal 15");
  // Neither the output nor its temporary sibling is left.
  int left = 0;
  for (const auto& entry : fs::directory_iterator(base)) {
    (void)entry;
    ++left;
  }
  EXPECT_EQ(left, 0);
  fs::remove_all(base);
}

}  // namespace
}  // namespace boresight::io
