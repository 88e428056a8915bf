// Output directories appear whole on Commit or not at all; text files report errors.
#include "io/output_dir.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "io/text_file.h"
#include "tests/io/test_dirs.h"

namespace boresight::io {
namespace {
namespace fs = std::filesystem;
using testing::ScratchDir;

TEST(OutputDirTest, CommitRenamesTheTemporary) {
  ScratchDir scratch("out_commit");
  const std::string final_dir = scratch.path() + "/run";
  OutputDir out;
  std::string error;
  ASSERT_TRUE(out.Open(final_dir, &error)) << error;
  EXPECT_EQ(out.path(), final_dir + ".tmp-" + std::to_string(::getpid()));
  EXPECT_TRUE(fs::is_directory(out.path()));
  EXPECT_FALSE(fs::exists(final_dir));
  ASSERT_TRUE(WriteTextFile(out.path() + "/report.md", "# hi\n", &error)) << error;
  ASSERT_TRUE(out.Commit(&error)) << error;
  EXPECT_TRUE(fs::exists(final_dir + "/report.md"));
  EXPECT_FALSE(fs::exists(out.path()));
  EXPECT_FALSE(out.Commit(&error));  // once only
}

TEST(OutputDirTest, UncommittedLeavesNothing) {
  ScratchDir scratch("out_abandon");
  const std::string final_dir = scratch.path() + "/run";
  std::string temp;
  {
    OutputDir out;
    std::string error;
    ASSERT_TRUE(out.Open(final_dir, &error)) << error;
    temp = out.path();
    ASSERT_TRUE(WriteTextFile(temp + "/partial.csv", "a\n", &error));
  }
  EXPECT_FALSE(fs::exists(temp));
  EXPECT_FALSE(fs::exists(final_dir));
  EXPECT_TRUE(fs::is_empty(scratch.path()));
}

TEST(OutputDirTest, RefusesAnExistingDirectory) {
  ScratchDir scratch("out_exists");
  const std::string final_dir = scratch.path() + "/run";
  fs::create_directory(final_dir);
  OutputDir out;
  std::string error;
  EXPECT_FALSE(out.Open(final_dir + "/", &error));
  EXPECT_EQ(error, final_dir + ": expected a directory that does not exist yet, found one "
                               "(refusing to overwrite it)");
}

TEST(OutputDirTest, CommitDoesNotReplaceADirectoryCreatedMeanwhile) {
  ScratchDir scratch("out_race");
  const std::string final_dir = scratch.path() + "/run";
  OutputDir out;
  std::string error;
  ASSERT_TRUE(out.Open(final_dir, &error)) << error;
  fs::create_directory(final_dir);
  EXPECT_FALSE(out.Commit(&error));
  EXPECT_EQ(error.rfind(final_dir + ": expected to rename ", 0), 0u) << error;
}

TEST(OutputDirTest, ExplainsAMissingOrReadOnlyParent) {
  ScratchDir scratch("out_parent");
  OutputDir out;
  std::string error;
  EXPECT_FALSE(out.Open(scratch.path() + "/missing/run", &error));
  EXPECT_EQ(error, scratch.path() + "/missing/run: expected an existing parent directory " +
                       scratch.path() + "/missing, found none");
  if (::geteuid() == 0) GTEST_SKIP() << "root can write anywhere";
  const std::string ro = scratch.path() + "/ro";
  fs::create_directory(ro);
  fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
  OutputDir out2;
  EXPECT_FALSE(out2.Open(ro + "/run", &error));
  EXPECT_EQ(error, ro + "/run: expected a writable parent directory " + ro +
                       ", found Permission denied");
  fs::permissions(ro, fs::perms::owner_all);
}

TEST(WriteNewFileTest, WritesWholeAndLeavesNoTemporary) {
  ScratchDir scratch("new_file");
  const std::string path = scratch.path() + "/camera.csv";
  std::string error;
  ASSERT_TRUE(WriteNewFile(path, "a,b\n1,2\n", &error)) << error;
  EXPECT_EQ(testing::ReadWholeFile(path), "a,b\n1,2\n");
  // Only the file: the temporary directory it was written in is gone.
  EXPECT_EQ(
      std::distance(fs::directory_iterator(scratch.path()), fs::directory_iterator()), 1);
}

TEST(WriteNewFileTest, RefusesAnExistingFileAndABadPath) {
  ScratchDir scratch("new_file_refused");
  const std::string path = scratch.path() + "/camera.csv";
  testing::WriteWholeFile(path, "old\n");
  std::string error;
  EXPECT_FALSE(WriteNewFile(path, "new\n", &error));
  EXPECT_EQ(error, path +
                       ": expected a file that does not exist yet, found one (refusing "
                       "to overwrite it)");
  EXPECT_EQ(testing::ReadWholeFile(path), "old\n");
  EXPECT_FALSE(WriteNewFile(scratch.path() + "/dir/", "x", &error));
  EXPECT_EQ(error, "'" + scratch.path() +
                       "/dir/': expected a file name, found a directory path");
  EXPECT_FALSE(WriteNewFile(scratch.path() + "/none/x.csv", "x", &error));
  EXPECT_EQ(error, scratch.path() +
                       "/none/x.csv: expected an existing parent directory " +
                       scratch.path() + "/none, found none");
  EXPECT_EQ(
      std::distance(fs::directory_iterator(scratch.path()), fs::directory_iterator()), 1);
}

TEST(TextFileTest, ReportsFailures) {
  std::string error;
  EXPECT_FALSE(WriteTextFile("/nonexistent_dir_for_boresight/x.txt", "x", &error));
  EXPECT_EQ(error, "/nonexistent_dir_for_boresight/x.txt: expected a writable file, found "
                   "No such file or directory");
  if (fs::exists("/dev/full")) {
    EXPECT_FALSE(WriteTextFile("/dev/full", std::string(1 << 16, 'x'), &error));
    EXPECT_EQ(error.rfind("/dev/full: expected a writable file, found No space left", 0), 0u)
        << error;
  }
}

}  // namespace
}  // namespace boresight::io
