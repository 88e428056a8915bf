// README's "Coordinates in other reference systems and DEMs" block, run as written (from
// the source directory, out/ in a scratch directory): each command exits 0, validate
// names the system, and georef writes the objects in both systems on the DEM.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tests/apps/app_test_util.h"

namespace boresight {
namespace {

const std::string kSource = BORESIGHT_SOURCE_DIR;

// The sh block after the heading, its continuation lines joined.
std::vector<std::string> ReadmeCommands() {
  std::istringstream in(testing::ReadFile(kSource + "/README.md"));
  std::vector<std::string> commands;
  bool in_section = false, in_block = false;
  std::string pending;
  for (std::string line; std::getline(in, line);) {
    if (line == "### Coordinates in other reference systems and DEMs") in_section = true;
    if (!in_section) continue;
    if (line.rfind("```", 0) == 0) {
      if (in_block) break;
      in_block = true;
      continue;
    }
    if (!in_block) continue;
    line = line.substr(0, line.find("  #"));  // a trailing comment
    while (!line.empty() && line.back() == ' ') line.pop_back();
    const bool continued = !line.empty() && line.back() == '\\';
    if (continued) line.pop_back();
    const size_t start = line.find_first_not_of(' ');
    pending += line.substr(start == std::string::npos ? line.size() : start);
    if (continued) continue;
    if (!pending.empty()) commands.push_back(pending);
    pending.clear();
  }
  return commands;
}

TEST(ReadmeDemTest, TheBlockRunsAsWritten) {
  const std::vector<std::string> commands = ReadmeCommands();
  ASSERT_EQ(commands.size(), 3u);
  const std::string scratch = testing::MakeTempDir("readme_dem");
  std::filesystem::create_directories(scratch + "/out");  // as `make run` leaves it
  std::string validate_out;
  for (std::string c : commands) {
    ASSERT_EQ(c.rfind("build/boresight ", 0), 0u) << c;
    // The README's paths are relative to the source directory; out/ goes to scratch.
    for (const auto& [from, to] :
         {std::pair<std::string, std::string>{"=out/", "=" + scratch + "/out/"},
          {"data/examples/", kSource + "/data/examples/"}})
      for (size_t at = c.find(from); at != std::string::npos;
           at = c.find(from, at + to.size()))
        c.replace(at, from.size(), to);
    const testing::CommandResult r =
        testing::RunBoresight(c.substr(16) + " --minloglevel=2");
    ASSERT_EQ(r.exit_code, 0) << c << "\n" << r.err;
    if (c.find(" validate ") != std::string::npos) validate_out = r.out;
  }
  EXPECT_NE(validate_out.find("crs.txt 'EPSG:32636+5773' (WGS 84 / UTM zone 36N + EGM96 "
                              "height)"),
            std::string::npos)
      << validate_out;
  const std::string objects = testing::ReadFile(scratch + "/out/geo_dem/objects.csv");
  EXPECT_NE(objects.find(",h_m,x_crs,y_crs,h_crs,"), std::string::npos) << objects;
  EXPECT_NE(objects.find(",terrain,"), std::string::npos) << objects;
  std::filesystem::remove_all(scratch);
}

}  // namespace
}  // namespace boresight
