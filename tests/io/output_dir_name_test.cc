// Output names at the file system's limits (issue 12 class 7): a final name of up to
// NAME_MAX (255 bytes) works although "<name>.tmp-<pid>" would not fit, its temporary is
// still found when stale, and a longer name or path is refused saying so.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <climits>
#include <filesystem>
#include <string>

#include "io/output_dir.h"
#include "io/text_file.h"
#include "tests/io/test_dirs.h"

namespace boresight::io {
namespace {
namespace fs = std::filesystem;
using testing::ScratchDir;

TEST(OutputDirNameTest, ANameOfNameMaxBytesIsCommitted) {
  ScratchDir scratch("out_name_max");
  for (const size_t length : {240u, 241u, 254u, 255u}) {
    const std::string final_dir = scratch.path() + "/" + std::string(length, 'n');
    OutputDir out;
    std::string error;
    ASSERT_TRUE(out.Open(final_dir, &error)) << length << ": " << error;
    EXPECT_LE(fs::path(out.path()).filename().string().size(), 255u);
    EXPECT_EQ(fs::path(out.path()).parent_path(), fs::path(scratch.path()));
    ASSERT_TRUE(WriteTextFile(out.path() + "/report.md", "# hi\n", &error)) << error;
    ASSERT_TRUE(out.Commit(&error)) << error;
    EXPECT_TRUE(fs::exists(final_dir + "/report.md"));
  }
  // Only the four outputs: no temporary left.
  EXPECT_EQ(
      std::distance(fs::directory_iterator(scratch.path()), fs::directory_iterator()), 4);
}

TEST(OutputDirNameTest, LongNamesKeepDistinctTemporaries) {
  ScratchDir scratch("out_name_distinct");
  const std::string a = scratch.path() + "/" + std::string(250, 'n') + "a";
  const std::string b = scratch.path() + "/" + std::string(250, 'n') + "b";
  OutputDir out_a, out_b;
  std::string error;
  ASSERT_TRUE(out_a.Open(a, &error)) << error;
  ASSERT_TRUE(out_b.Open(b, &error)) << error;
  EXPECT_NE(out_a.path(), out_b.path());
}

TEST(OutputDirNameTest, AStaleTemporaryOfALongNameIsRemoved) {
  ScratchDir scratch("out_name_stale");
  const std::string final_dir = scratch.path() + "/" + std::string(250, 's');
  std::string temp, error;
  {
    OutputDir probe;
    ASSERT_TRUE(probe.Open(final_dir, &error)) << error;
    temp = probe.path();
  }
  // The same name with the pid of a process that is gone.
  const pid_t child = fork();
  if (child == 0) _exit(0);
  ASSERT_GT(child, 0);
  waitpid(child, nullptr, 0);
  const std::string own = std::to_string(getpid());
  ASSERT_EQ(temp.substr(temp.size() - own.size()), own);
  const std::string stale =
      temp.substr(0, temp.size() - own.size()) + std::to_string(child);
  ASSERT_TRUE(fs::create_directory(stale));
  OutputDir out;
  ASSERT_TRUE(out.Open(final_dir, &error)) << error;
  EXPECT_FALSE(fs::exists(stale));
}

TEST(OutputDirNameTest, RefusesANameOverNameMax) {
  ScratchDir scratch("out_name_long");
  const std::string final_dir = scratch.path() + "/" + std::string(300, 'x');
  OutputDir out;
  std::string error;
  EXPECT_FALSE(out.Open(final_dir, &error));
  EXPECT_EQ(error, final_dir + ": expected a file name of at most 255 bytes, found 300");
  // A folder on the way counts too.
  EXPECT_FALSE(out.Open(scratch.path() + "/" + std::string(256, 'x') + "/run", &error));
  EXPECT_NE(error.find(": expected a file name of at most 255 bytes, found 256"),
            std::string::npos)
      << error;
}

TEST(OutputDirNameTest, RefusesAPathOverPathMax) {
  std::string path = "/tmp";
  while (path.size() < PATH_MAX) path += "/" + std::string(200, 'p');
  OutputDir out;
  std::string error;
  EXPECT_FALSE(out.Open(path, &error));
  EXPECT_NE(error.find(": expected a path of at most 4080 bytes (PATH_MAX less the "
                       "temporary's suffix), found " +
                       std::to_string(path.size())),
            std::string::npos)
      << error;
}

}  // namespace
}  // namespace boresight::io
