// Hostile input through the real executable: every tests/data/bad_cli/<case>/ holds a
// case.txt (args, expected exit code and the exact stderr line, with {SET} {OUT} {TMP}
// {SRC} placeholders) and files laid over a good base set. Each case must exit 1 (bad
// data) or 2 (bad usage), print exactly that one line, nothing on stdout, and leave the
// scratch directory as it found it (no output directory, no temporary sibling).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "app_test_util.h"

namespace boresight::testing {
namespace {

namespace fs = std::filesystem;
const std::string kSource = BORESIGHT_SOURCE_DIR;
const std::string kCases = kSource + "/tests/data/bad_cli";

struct HostileCase {
  std::string args, stderr_line, needs, base = "tests/data/good", mkdir;
  int exit_code = -1;
};

// case.txt: "key: value" lines (args, exit, stderr, and optionally needs: a command
// that must be registered, base: the set to start from, mkdir: a directory to create
// first); '#' lines say why the case exists.
HostileCase ReadCase(const std::string& dir) {
  HostileCase c;
  std::ifstream in(dir + "/case.txt");
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const size_t colon = line.find(": ");
    if (colon == std::string::npos) {
      ADD_FAILURE() << dir << "/case.txt: expected 'key: value', found '" << line << "'";
      continue;
    }
    const std::string key = line.substr(0, colon), value = line.substr(colon + 2);
    if (key == "args") c.args = value;
    else if (key == "exit") c.exit_code = std::stoi(value);
    else if (key == "stderr") c.stderr_line = value;
    else if (key == "needs") c.needs = value;
    else if (key == "base") c.base = value;
    else if (key == "mkdir") c.mkdir = value;
    else ADD_FAILURE() << dir << "/case.txt: unknown key " << key;
  }
  return c;
}

std::string Expand(std::string text, const std::string& tmp) {
  const std::vector<std::pair<std::string, std::string>> vars = {
      {"{SET}", tmp + "/set"}, {"{OUT}", tmp + "/out"}, {"{TMP}", tmp}, {"{SRC}", kSource}};
  for (const auto& [name, value] : vars)
    for (size_t at = text.find(name); at != std::string::npos;
         at = text.find(name, at + value.size()))
      text.replace(at, name.size(), value);
  return text;
}

// The base set, then the case's files over it, then the paths listed in remove.txt.
void MakeSet(const std::string& case_dir, const std::string& base, const std::string& dest) {
  fs::copy(kSource + "/" + base, dest, fs::copy_options::recursive);
  for (const auto& entry : fs::recursive_directory_iterator(case_dir)) {
    if (!entry.is_regular_file()) continue;
    const fs::path rel = fs::relative(entry.path(), case_dir);
    if (rel == "case.txt" || rel == "remove.txt") continue;
    fs::create_directories((fs::path(dest) / rel).parent_path());
    fs::copy_file(entry.path(), fs::path(dest) / rel, fs::copy_options::overwrite_existing);
  }
  std::ifstream remove(case_dir + "/remove.txt");
  for (std::string line; std::getline(remove, line);)
    if (!line.empty()) fs::remove_all(fs::path(dest) / line);
}

// Every path under `dir`, relative: what a failed run must leave unchanged.
std::set<std::string> Tree(const std::string& dir) {
  std::set<std::string> paths;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    paths.insert(fs::relative(entry.path(), dir).string());
  return paths;
}

bool CommandRegistered(const std::string& name) {
  static const std::string help = RunBoresight("help").out;
  return help.find("\n  " + name + " ") != std::string::npos;
}

std::vector<std::string> CaseNames() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(kCases))
    if (entry.is_directory()) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

class HostileCliTest : public ::testing::TestWithParam<std::string> {};

TEST_P(HostileCliTest, OneLineRightExitCodeNothingLeftBehind) {
  const std::string case_dir = kCases + "/" + GetParam();
  const HostileCase c = ReadCase(case_dir);
  ASSERT_FALSE(c.args.empty()) << case_dir << "/case.txt has no args";
  ASSERT_TRUE(c.exit_code == 1 || c.exit_code == 2) << "exit must be 1 or 2";
  if (!c.needs.empty() && !CommandRegistered(c.needs))
    GTEST_SKIP() << "command '" << c.needs << "' is not registered yet (boresight help)";
  const std::string tmp = MakeTempDir("hostile");
  ASSERT_FALSE(tmp.empty());
  MakeSet(case_dir, c.base, tmp + "/set");
  if (!c.mkdir.empty()) fs::create_directories(Expand(c.mkdir, tmp));
  const std::set<std::string> before = Tree(tmp);

  const std::string args = Expand(c.args, tmp);
  const CommandResult r = RunBoresight(args);
  EXPECT_EQ(r.exit_code, c.exit_code) << args << "\n" << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "stderr:\n" << r.err;
  EXPECT_EQ(r.err, Expand(c.stderr_line, tmp) + "\n") << args;
  EXPECT_EQ(r.out, "") << args;
  if (c.exit_code == 1) {
    // Bad data: the file (and line) at fault, what was expected, what was found.
    EXPECT_NE(r.err.find("expected "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("found "), std::string::npos) << r.err;
  } else {
    EXPECT_NE(r.err.find("--"), std::string::npos) << "a usage error names the flag: " << r.err;
  }
  EXPECT_EQ(Tree(tmp), before) << args << ": the run left files behind";
  fs::remove_all(tmp);
}

INSTANTIATE_TEST_SUITE_P(BadCli, HostileCliTest, ::testing::ValuesIn(CaseNames()),
                         [](const auto& info) { return info.param; });

TEST(HostileCliTest, HasAtLeast30Cases) { EXPECT_GE(CaseNames().size(), 30u); }

}  // namespace
}  // namespace boresight::testing
