// The malformed-input corpus: each tests/data/bad/<case>/ replaces (or, via remove.txt,
// deletes) files of tests/data/good (or of the set its base.txt names, such as
// good_telemetry), and expected_error.txt holds the exact one-line message, with DIR
// standing for the set's directory. Each case is read twice: by the reader, and by the
// real executable (`boresight validate`), so that `make test-sanitize` runs the whole
// corpus through the command a user runs, under ASan and UBSan.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "io/image_set_io.h"
#include "tests/io/test_dirs.h"

namespace boresight::io {
namespace {
namespace fs = std::filesystem;
using testing::DataDir;

std::vector<std::string> CaseNames() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(DataDir() + "/bad"))
    if (entry.is_directory()) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

class CorpusTest : public ::testing::TestWithParam<std::string> {};

TEST_P(CorpusTest, RejectsWithTheExactMessage) {
  const std::string case_dir = DataDir() + "/bad/" + GetParam();
  testing::ScratchDir scratch("corpus_" + GetParam());
  const std::string dir = scratch.path() + "/set";
  testing::MakeOverlaySet(case_dir, dir);
  ImageSet set;
  std::string error;
  ASSERT_FALSE(ReadImageSet(dir, &set, &error)) << GetParam() << " was accepted";
  ASSERT_EQ(error.find('\n'), std::string::npos) << error;
  ASSERT_EQ(error.rfind(dir, 0), 0u) << "error does not start with the path: " << error;
  const std::string message = "DIR" + error.substr(dir.size());
  std::string expected = testing::ReadWholeFile(case_dir + "/expected_error.txt");
  while (!expected.empty() && expected.back() == '\n') expected.pop_back();
  EXPECT_EQ(message, expected);
}

// The same message from the command, alone on stderr, exit 1, nothing on stdout.
TEST_P(CorpusTest, ValidateRefusesWithTheSameMessage) {
  const std::string case_dir = DataDir() + "/bad/" + GetParam();
  testing::ScratchDir scratch("corpus_app_" + GetParam());
  const std::string dir = scratch.path() + "/set";
  testing::MakeOverlaySet(case_dir, dir);
  const std::string out = scratch.path() + "/stdout", err = scratch.path() + "/stderr";
  const std::string command = std::string(BORESIGHT_BINARY) + " validate --dataset='" +
                              dir + "' >" + out + " 2>" + err;
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status)) << GetParam() << ": killed by a signal";
  EXPECT_EQ(WEXITSTATUS(status), 1) << GetParam();
  EXPECT_EQ(testing::ReadWholeFile(out), "");
  std::string expected = testing::ReadWholeFile(case_dir + "/expected_error.txt");
  while (!expected.empty() && expected.back() == '\n') expected.pop_back();
  const std::string found = testing::ReadWholeFile(err);
  ASSERT_EQ(found.rfind(dir, 0), 0u) << "stderr does not start with the path: " << found;
  EXPECT_EQ("DIR" + found.substr(dir.size()), expected + "\n");
}

INSTANTIATE_TEST_SUITE_P(Bad, CorpusTest, ::testing::ValuesIn(CaseNames()),
                         [](const auto& info) { return info.param; });

TEST(CorpusTest, HasAtLeast25Cases) { EXPECT_GE(CaseNames().size(), 25u); }

}  // namespace
}  // namespace boresight::io
