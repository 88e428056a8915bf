// The real executable end to end: simulate (Table 1) -> calibrate -> simulate (Table 3)
// -> georef, and adjust on a joint set; exit codes, files written, usage errors, a bad
// terrain grid as bad data (exit 1, no partial output).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "ba/georef/terrain.h"
#include "ba/model/units.h"
#include "io/terrain_io.h"

namespace boresight {
namespace {

namespace fs = std::filesystem;

struct Scratch {
  explicit Scratch(const std::string& name)
      : path((fs::temp_directory_path() /
              ("boresight_georef_" + name + "_" + std::to_string(::getpid())))
                 .string()) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~Scratch() { fs::remove_all(path); }
  std::string path;
};

int RunApp(const std::string& args, const Scratch& s, std::string* err = nullptr) {
  const std::string e = s.path + "/stderr";
  const int status = std::system(
      (std::string(BORESIGHT_BINARY) + " " + args + " >" + s.path + "/stdout 2>" + e)
          .c_str());
  if (err != nullptr) {
    std::ifstream in(e);
    std::stringstream ss;
    ss << in.rdbuf();
    *err = ss.str();
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string Flags(const std::string& table) {
  return "--flagfile=" + std::string(BORESIGHT_SOURCE_DIR) + "/data/experiments/" +
         table + ".flags --seed=3 --run=0";
}

TEST(GeorefAppTest, SimulateCalibrateGeorefOnTable3) {
  Scratch s("e2e");
  const std::string d = s.path;
  ASSERT_EQ(RunApp("simulate " + Flags("table1") + " --out=" + d + "/cal_set", s), 0);
  ASSERT_EQ(RunApp("calibrate --dataset=" + d + "/cal_set --out=" + d + "/cal", s), 0);
  ASSERT_EQ(RunApp("simulate " + Flags("table3") + " --out=" + d + "/geo_set", s), 0);
  std::string err;
  ASSERT_EQ(RunApp("georef --dataset=" + d + "/geo_set --calibration=" + d +
                       "/cal/calibration.csv --out=" + d + "/geo",
                   s, &err),
            0)
      << err;
  for (const char* f : {"points.csv", "objects.csv", "residuals.csv", "report.md"})
    EXPECT_TRUE(fs::exists(d + "/geo/" + f)) << f;
  std::ifstream report(d + "/geo/report.md");
  std::stringstream md;
  md << report.rdbuf();
  EXPECT_NE(md.str().find("WAS propagated"), std::string::npos);

  // Single image on a terrain grid, and the fuzzy observer, on the Table 4 set.
  ASSERT_EQ(RunApp("simulate " + Flags("table4") + " --out=" + d + "/one_set", s), 0);
  const std::string terrain = std::string(BORESIGHT_SOURCE_DIR) + "/tests/data/terrain/";
  EXPECT_EQ(RunApp("georef --dataset=" + d + "/one_set --calibration=" + d +
                       "/cal/calibration.csv --height_source=terrain:" + terrain +
                       "flat40.csv --out=" + d + "/one",
                   s, &err),
            0)
      << err;
  EXPECT_EQ(
      RunApp("georef --dataset=" + d + "/one_set --calibration=" + d +
                 "/cal/calibration.csv --single_solver=fuzzy --passes=20000 --out=" + d +
                 "/fuzzy",
             s, &err),
      0)
      << err;
  // Bad data: exit 1, the file and line named, nothing written.
  EXPECT_EQ(RunApp("georef --dataset=" + d + "/one_set --calibration=" + d +
                       "/cal/calibration.csv --height_source=terrain:" + terrain +
                       "bad_number.csv --out=" + d + "/bad",
                   s, &err),
            1);
  EXPECT_NE(err.find("bad_number.csv:5:"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(d + "/bad"));
  // Usage: exit 2.
  EXPECT_EQ(RunApp("georef --dataset=" + d + "/one_set --out=" + d + "/x", s, &err), 2);
  EXPECT_EQ(RunApp("georef --dataset=" + d + "/one_set --calibration=" + d +
                       "/cal/calibration.csv --method=both --out=" + d + "/x",
                   s, &err),
            2);
  EXPECT_FALSE(fs::exists(d + "/x"));
}

TEST(GeorefAppTest, AdjustWritesEverything) {
  Scratch s("adjust");
  const std::string d = s.path;
  ASSERT_EQ(RunApp("simulate " + Flags("table1") +
                       " --object_grid=4 '--check_points=300,-200,0;-500,400,0' --out=" +
                       d + "/set",
                   s),
            0);
  std::string err;
  ASSERT_EQ(RunApp("adjust --dataset=" + d + "/set --out=" + d + "/adj", s, &err), 0)
      << err;
  for (const char* f :
       {"calibration.csv", "points.csv", "objects.csv", "residuals.csv", "report.md"})
    EXPECT_TRUE(fs::exists(d + "/adj/" + f)) << f;
  std::ifstream report(d + "/adj/report.md");
  std::stringstream md;
  md << report.rdbuf();
  EXPECT_NE(md.str().find("Compared with calibrate-then-georef"), std::string::npos);
  EXPECT_NE(md.str().find("Over 2 check point(s)"), std::string::npos);
  EXPECT_EQ(RunApp("adjust --dataset=" + d + "/set --out=" + d + "/adj", s, &err),
            2);  // exists
}

TEST(TerrainIoTest, ReadsAGridAndRejectsBadOnes) {
  const std::string dir = std::string(BORESIGHT_SOURCE_DIR) + "/tests/data/terrain/";
  TerrainGrid grid;
  std::string error;
  ASSERT_TRUE(io::ReadTerrainGrid(dir + "flat40.csv", &grid, &error)) << error;
  EXPECT_EQ(grid.n_lat, 5);
  EXPECT_EQ(grid.n_lon, 5);
  double h = 0.0;
  ASSERT_TRUE(grid.HeightAt(50.0 * kDegToRad, 30.0 * kDegToRad, &h, &error)) << error;
  EXPECT_DOUBLE_EQ(h, 40.0);
  EXPECT_FALSE(io::ReadTerrainGrid(dir + "missing_node.csv", &grid, &error));
  EXPECT_NE(error.find("expected a node at lat 1"), std::string::npos) << error;
  EXPECT_FALSE(io::ReadTerrainGrid(dir + "duplicate_node.csv", &grid, &error));
  EXPECT_NE(error.find("duplicate_node.csv:6: expected each grid node once"),
            std::string::npos)
      << error;
  EXPECT_FALSE(io::ReadTerrainGrid(dir + "nonexistent.csv", &grid, &error));
}

}  // namespace
}  // namespace boresight
