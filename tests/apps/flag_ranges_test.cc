// The flag-range table (apps/flag_ranges.h) against the binary and the docs: every
// numeric flag any command lists in its --help has an entry of its kind (a new flag
// without a range fails here), no entry is stale, every default is accepted, and
// docs/flags.md states exactly the table's ranges and reasons. Also the messages.
#include "apps/flag_ranges.h"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <sstream>
#include <string>

#include "app_test_util.h"

namespace boresight::app {
namespace {

struct HelpFlag {
  std::string type, default_value;
};

std::vector<std::string> CommandNames() {
  std::vector<std::string> names;
  std::istringstream in(testing::RunBoresight("help").out);
  bool listing = false;
  for (std::string line; std::getline(in, line);) {
    if (line == "commands:")
      listing = true;
    else if (listing && line.rfind("  ", 0) == 0)
      names.push_back(line.substr(2, line.find(' ', 2) - 2));
  }
  return names;
}

// Each flag of `command --help`: "  --name (description)" then
// "      type: T  default: D".
std::map<std::string, HelpFlag> HelpFlags(const std::string& command) {
  std::map<std::string, HelpFlag> flags;
  std::istringstream in(testing::RunBoresight(command + " --help").out);
  std::string name;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("  --", 0) == 0) {
      name = line.substr(4, line.find(' ', 4) - 4);
    } else if (const size_t t = line.find("type: ");
               t != std::string::npos && !name.empty()) {
      const size_t d = line.find("  default: ");
      flags[name] = {line.substr(t + 6, d - t - 6), line.substr(d + 11)};
      name.clear();
    }
  }
  return flags;
}

bool IsNumeric(const std::string& type) {
  return type == "int32" || type == "int64" || type == "uint32" || type == "uint64" ||
         type == "double";
}

TEST(FlagRangesTest, EveryNumericFlagOfEveryCommandHasItsRange) {
  const std::vector<std::string> commands = CommandNames();
  ASSERT_GE(commands.size(), 8u);
  std::set<std::string> seen;
  for (const std::string& command : commands) {
    const auto flags = HelpFlags(command);
    EXPECT_FALSE(flags.empty()) << command;
    for (const auto& [name, flag] : flags) {
      if (!IsNumeric(flag.type)) {
        EXPECT_EQ(FindFlagRange(name), nullptr) << "--" << name << " is a " << flag.type;
        continue;
      }
      seen.insert(name);
      const FlagRange* range = FindFlagRange(name);
      ASSERT_NE(range, nullptr)
          << "--" << name << " (" << command << ") has no entry in apps/flag_ranges.cc";
      EXPECT_EQ(range->kind == FlagKind::kNumber, flag.type == "double") << name;
      // camera's --pixel_m defaults to 0, "required": the value given is checked.
      if (command == "camera" && name == "pixel_m") continue;
      EXPECT_EQ(CheckFlagValue(name, flag.default_value), "")
          << command << ": the default of --" << name << " is outside its range";
    }
  }
  for (const FlagRange& r : FlagRanges())
    EXPECT_TRUE(seen.count(r.name)) << "--" << r.name << ": no command has this flag";
}

TEST(FlagRangesTest, DocsTableIsTheCodeTable) {
  // docs/flags.md: "| `--name` | accepted values | why the limit |", one row per entry.
  const std::string doc =
      testing::ReadFile(std::string(BORESIGHT_SOURCE_DIR) + "/docs/flags.md");
  ASSERT_FALSE(doc.empty());
  std::map<std::string, std::string> rows;
  std::istringstream in(doc);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("| `--", 0) != 0) continue;
    const size_t end = line.find('`', 5);
    rows[line.substr(5, end - 5)] = line;
  }
  for (const FlagRange& r : FlagRanges()) {
    const std::string expected =
        std::string("| `--") + r.name + "` | " + ExpectedText(r) + " | " + r.why + " |";
    auto it = rows.find(r.name);
    ASSERT_NE(it, rows.end()) << "docs/flags.md has no row\n" << expected;
    EXPECT_EQ(it->second, expected);
    rows.erase(it);
  }
  for (const auto& [name, line] : rows)
    ADD_FAILURE() << "docs/flags.md: no flag --" << name;
}

TEST(FlagRangesTest, Messages) {
  // Non-finite doubles, whatever the range; the value as written.
  EXPECT_EQ(CheckFlagValue("qw_ek", "nan"),
            "--qw_ek: expected a finite number, found nan");
  EXPECT_EQ(CheckFlagValue("qw_ek", "-inf"),
            "--qw_ek: expected a finite number, found -inf");
  EXPECT_EQ(CheckFlagValue("qw_ek", "0.5"), "");
  // A sigma's floor refuses zero, subnormals and squares that underflow.
  const std::string sigma =
      "--height_sigma_m: expected a finite number in [1e-06, 10000], found ";
  const std::string why = " (a sigma, m: from the readers' floor to 10 km)";
  EXPECT_EQ(CheckFlagValue("height_sigma_m", "0"), sigma + "0" + why);
  EXPECT_EQ(CheckFlagValue("height_sigma_m", "0x1p-1074"), sigma + "0x1p-1074" + why);
  EXPECT_EQ(CheckFlagValue("height_sigma_m", "1e-300"), sigma + "1e-300" + why);
  EXPECT_EQ(CheckFlagValue("height_sigma_m", "1e-6"), "");
  // Open bounds; a special value keeps its meaning.
  EXPECT_EQ(CheckFlagValue("fuzzy_lambda", "2"),
            "--fuzzy_lambda: expected a finite number in (0, 2), found 2");
  EXPECT_EQ(CheckFlagValue("reject_sigma", "0"), "");
  EXPECT_EQ(
      CheckFlagValue("reject_sigma", "1"),
      "--reject_sigma: expected 0 (off) or a finite number in [2, 1000000], found 1");
  EXPECT_EQ(CheckFlagValue("max_condition", "1"),
            "--max_condition: expected a finite number > 1, found 1");
  EXPECT_EQ(CheckFlagValue("threads", "0"), "");
  // Integers, in gflags' bases (0x hex, else decimal) and up to uint64.
  EXPECT_EQ(CheckFlagValue("runs", "0x10"), "");
  EXPECT_EQ(CheckFlagValue("runs", "2147483647"),
            "--runs: expected an integer in [1, 100000], found 2147483647 (every run's "
            "record is kept in memory for the summaries)");
  EXPECT_EQ(CheckFlagValue("seed", "18446744073709551615"), "");
  EXPECT_EQ(
      CheckFlagValue("n_images", "-3"),
      "--n_images: expected 0 (use --pitches_deg) or an integer in [1, 1000], found -3 "
      "(every image observes every point)");
  EXPECT_EQ(CheckFlagValue("no_such_flag", "inf"), "");
}

TEST(FlagRangesTest, BoundText) {
  EXPECT_EQ(BoundText(200000), "200000");
  EXPECT_EQ(BoundText(1e-6), "1e-06");
  EXPECT_EQ(BoundText(-5000), "-5000");
  EXPECT_EQ(BoundText(0.1), "0.1");
}

}  // namespace
}  // namespace boresight::app
