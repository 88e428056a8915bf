// Every command README.md and docs/*.md show is run, in page order, against the build's
// executable, so that a documented command cannot go stale. What counts as a command, and
// the `# not run: REASON` / `# exit N` markers, are in doc_commands.h (and
// docs/README.md). Each page runs in its own scratch directory standing for the top of a
// clone after `make run`: data/, tests/ and scripts/ link to the source, out/ exists and
// is empty. The test's own exceptions, each explicit below (kMakeTargets,
// ShortenedForTest):
// - `make run` runs scripts/run-main.sh on this build (the build is this test's own);
//   `make test` and `make test-sanitize` are the suite this test belongs to: not run.
// - `boresight experiment` and `boresight campaign` run with --runs=2 (the pages' 100-
//   to 1000-run series take minutes; two runs go through every row and solver and
//   write every file), and
//   `boresight plan` with at most --draws=2 (its default 20 draws of each geometry).
#include "tests/docs/doc_commands.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/apps/app_test_util.h"

namespace boresight::testing {
namespace {

namespace fs = std::filesystem;
const std::string kSource = BORESIGHT_SOURCE_DIR;
using Kind = DocCommand::Kind;

TEST(ExtractDocCommandsTest, FencedIndentedContinuedAndMarked) {
  const std::string page =
      "Prose with `boresight plan --flagfile=F` inline: a synopsis.\n"
      "```sh\n"
      "make run     # build and run\n"
      "mkdir x && cp a x/a\n"
      "# a comment\n"
      "build/boresight calibrate --dataset=D \\\n"
      "    --out=out/cal   # the angles\n"
      "```\n"
      "```\n"
      "boresight georef: --x: expected ..., found ...\n"
      "cmake -S . -B build\n"
      "boresight validate --dataset=bad   # exit 1\n"
      "```\n"
      "\n"
      "    boresight experiment --flagfile=F --runs=1000   # not run: an hour\n"
      "    boresight calibrate: warning: quoted output\n"
      "- a list item:\n"
      "\n"
      "      $ boresight --version\n";
  const std::vector<DocCommand> c = ExtractDocCommands(page);
  ASSERT_EQ(c.size(), 6u);
  EXPECT_EQ(c[0].kind, Kind::kMake);
  EXPECT_EQ(c[0].text, "make run     # build and run");
  EXPECT_EQ(c[0].line, 3);
  EXPECT_EQ(c[1].kind, Kind::kShell);
  EXPECT_EQ(c[2].kind, Kind::kBoresight);
  EXPECT_EQ(c[2].text,
            "build/boresight calibrate --dataset=D --out=out/cal   # the angles");
  EXPECT_EQ(c[2].line, 6);
  EXPECT_EQ(c[3].text, "boresight validate --dataset=bad");
  EXPECT_EQ(c[3].exit_code, 1);
  EXPECT_EQ(c[4].text, "boresight experiment --flagfile=F --runs=1000");
  EXPECT_EQ(c[4].not_run, "an hour");
  EXPECT_EQ(c[5].text, "boresight --version");
  EXPECT_EQ(c[5].line, 19);
}

// `make <target>` as the test runs it; an empty command: not run, for the reason given.
struct MakeTarget {
  std::string command, not_run;
};

std::map<std::string, MakeTarget> MakeTargets() {
  const std::string build = fs::path(BORESIGHT_BINARY).parent_path().string();
  return {{"run", {"scripts/run-main.sh '" + build + "'", ""}},
          {"test", {"", "the test suite this test is part of"}},
          {"test-sanitize", {"", "the test suite this test is part of, sanitized"}}};
}

// `command` without a trailing shell comment (a '#' after a blank, outside quotes), so
// that flags can be appended.
std::string WithoutComment(const std::string& command) {
  char quote = 0;
  for (size_t i = 0; i < command.size(); ++i) {
    const char ch = command[i];
    if (quote) {
      if (ch == quote) quote = 0;
    } else if (ch == '\'' || ch == '"') {
      quote = ch;
    } else if (ch == '#' && i > 0 && (command[i - 1] == ' ' || command[i - 1] == '\t')) {
      size_t end = i;
      while (end > 0 && (command[end - 1] == ' ' || command[end - 1] == '\t')) --end;
      return command.substr(0, end);
    }
  }
  return command;
}

// The page's boresight command with the test's shortening (see the top of the file).
std::string ShortenedForTest(std::string command) {
  command = WithoutComment(command);
  std::string name;
  std::istringstream(command) >> name;
  auto set = [&](const std::string& flag, const std::string& value) {
    const std::regex given("(^|\\s)--" + flag + "=\\S+");
    if (std::regex_search(command, given))
      command = std::regex_replace(command, given, "$1--" + flag + "=" + value);
    else
      command += " --" + flag + "=" + value;
  };
  if (name == "experiment" || name == "campaign") set("runs", "2");
  if (name == "plan") {
    std::smatch m;
    if (!std::regex_search(command, m, std::regex("--draws=([0-9]+)")) ||
        std::stoi(m[1].str()) > 2)
      set("draws", "2");
  }
  return command;
}

// The page's command line for sh, from the scratch top: the executable for its first
// word and the shortening; "" when it is not run (the reason in `why`).
std::string ShellLine(const DocCommand& c, std::string* why) {
  if (!c.not_run.empty()) {
    *why = "marked in the page: " + c.not_run;
    return "";
  }
  if (c.kind == Kind::kShell) return c.text;
  const size_t space = c.text.find(' ');
  const std::string rest = space == std::string::npos ? "" : c.text.substr(space);
  if (c.kind == Kind::kMake) {
    std::string target;
    std::istringstream(rest) >> target;
    const auto targets = MakeTargets();
    const auto found = targets.find(target);
    if (found == targets.end()) {
      *why = "unknown";
      return "";
    }
    *why = found->second.not_run;
    return found->second.command;
  }
  return std::string(BORESIGHT_BINARY) + ShortenedForTest(rest);
}

std::vector<std::string> Pages() {
  std::vector<std::string> pages = {"README.md"};
  std::vector<std::string> docs;
  for (const auto& e : fs::directory_iterator(kSource + "/docs"))
    if (e.path().extension() == ".md")
      docs.push_back("docs/" + e.path().filename().string());
  std::sort(docs.begin(), docs.end());
  pages.insert(pages.end(), docs.begin(), docs.end());
  return pages;
}

class DocPageTest : public ::testing::TestWithParam<std::string> {};

TEST_P(DocPageTest, EveryCommandRuns) {
  const std::string page = GetParam();
  const std::vector<DocCommand> commands =
      ExtractDocCommands(ReadFile(kSource + "/" + page));
  const std::string top = MakeTempDir("docs");
  ASSERT_FALSE(top.empty());
  for (const char* linked : {"data", "tests", "scripts"})
    fs::create_directory_symlink(kSource + "/" + linked, top + "/" + linked);
  fs::create_directory(top + "/out");
  int ran = 0;
  for (const DocCommand& c : commands) {
    const std::string where = page + ":" + std::to_string(c.line);
    std::string why;
    const std::string line = ShellLine(c, &why);
    if (why == "unknown") {
      ADD_FAILURE() << where << ": `" << c.text
                    << "`: a make target this test does not know: add it to MakeTargets";
      continue;
    }
    if (line.empty()) {
      std::cout << "[ not run  ] " << where << ": " << c.text << " (" << why << ")\n";
      continue;
    }
    const std::string log = top + "/.command";
    const std::string sh = "cd '" + top + "' && (" + line + ") >'" + log + ".out' 2>'" +
                           log + ".err' </dev/null";
    const int status = std::system(sh.c_str());
    const int exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    ++ran;
    EXPECT_EQ(exit_code, c.exit_code)
        << where << ": " << c.text << "\nran: " << line << "\nstderr:\n"
        << ReadFile(log + ".err") << "stdout (end):\n"
        << ReadFile(log + ".out").substr(0, 2000);
    if (exit_code != c.exit_code) break;  // later commands may need its output
  }
  std::cout << page << ": ran " << ran << " of " << commands.size() << " command(s)\n";
  if (!HasFailure()) fs::remove_all(top);
}

std::string PageTestName(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param;
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Pages, DocPageTest, ::testing::ValuesIn(Pages()), PageTestName);

}  // namespace
}  // namespace boresight::testing
