// The real executable on reference systems and DEMs, with PROJ's cs2cs and GDAL's
// gdal_translate as the independent clients, on the campaign example (calibrated once
// per test): a UTM + EGM96 twin gives the same objects as the WGS 84 set (within 1 mm)
// and writes them in both systems;
// validate names the system and the undulation range cs2cs finds; a DEM written by GDAL
// in the test holds the single-image objects on its surface within its interpolation
// error, and its sd (--dem_sigma_m) enters their covariance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/apps/app_test_util.h"
#include "tests/io/gis_tools.h"
#include "tests/io/test_dirs.h"

namespace boresight {
namespace {

using io::testing::Cs2cs;
using io::testing::MakeCrsTwin;
using io::testing::RunTool;
using io::testing::Triple;
using testing::MakeTempDir;
using testing::ReadFile;
using testing::RunBoresight;

const std::string kSource = BORESIGHT_SOURCE_DIR;
const std::string kCampaign = kSource + "/data/examples/campaign";
constexpr char kUtm[] = "EPSG:32636+5773";  // the campaign's zone, EGM96 heights

// A CSV output by column name: rows of id -> column -> text.
struct Csv {
  std::vector<std::string> header;
  std::map<std::string, std::map<std::string, std::string>> rows;
  double Num(const std::string& id, const std::string& column) const {
    return std::stod(rows.at(id).at(column));
  }
};

Csv ReadCsv(const std::string& path) {
  Csv csv;
  std::istringstream in(ReadFile(path));
  auto split = [](const std::string& line) {
    std::vector<std::string> f;
    size_t start = 0;
    for (size_t at; (at = line.find(',', start)) != std::string::npos; start = at + 1)
      f.push_back(line.substr(start, at - start));
    f.push_back(line.substr(start));
    return f;
  };
  std::string line;
  std::getline(in, line);
  csv.header = split(line);
  while (std::getline(in, line)) {
    const std::vector<std::string> f = split(line);
    for (size_t i = 0; i < f.size() && i < csv.header.size(); ++i)
      csv.rows[f[0]][csv.header[i]] = f[i];
  }
  return csv;
}

bool HasColumn(const Csv& csv, const std::string& name) {
  return std::find(csv.header.begin(), csv.header.end(), name) != csv.header.end();
}

// A scratch directory with the campaign's calibration in cal/.
struct Scratch {
  Scratch() : path(MakeTempDir("gis")) {
    const testing::CommandResult r =
        RunBoresight("calibrate --dataset=" + kCampaign + " --out=" + path + "/cal");
    EXPECT_EQ(r.exit_code, 0) << r.err;
  }
  ~Scratch() { std::filesystem::remove_all(path); }
  std::string path;
};

void Georef(const Scratch& s, const std::string& set, const std::string& out,
            const std::string& flags = "") {
  const testing::CommandResult r =
      RunBoresight("georef --dataset=" + set + " --calibration=" + s.path +
                   "/cal/calibration.csv --out=" + out + " " + flags);
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(CrsAppTest, UtmEgm96TwinLocatesTheSameObjectsInBothSystems) {
  Scratch s;
  MakeCrsTwin(kCampaign, kUtm, s.path + "/utm");
  Georef(s, kCampaign, s.path + "/geo_wgs84");
  Georef(s, s.path + "/utm", s.path + "/geo_utm");
  const Csv a = ReadCsv(s.path + "/geo_wgs84/objects.csv"),
            b = ReadCsv(s.path + "/geo_utm/objects.csv");
  EXPECT_FALSE(HasColumn(a, "x_crs"));  // an old set's outputs as before
  ASSERT_TRUE(HasColumn(b, "x_crs") && HasColumn(b, "y_crs") && HasColumn(b, "h_crs"));
  ASSERT_EQ(a.rows.size(), b.rows.size());
  std::vector<std::string> located;
  std::vector<Triple> llh;
  for (const auto& [id, row] : a.rows) {
    ASSERT_EQ(row.at("located"), b.rows.at(id).at("located")) << id;
    if (row.at("located") != "1") continue;
    for (const char* c : {"x_m", "y_m", "z_m"})
      EXPECT_NEAR(a.Num(id, c), b.Num(id, c), 1e-3) << id << " " << c;
    EXPECT_NEAR(a.Num(id, "sd_u_m"), b.Num(id, "sd_u_m"), 1e-6) << id;
    located.push_back(id);
    llh.push_back({b.Num(id, "lat_deg"), b.Num(id, "lon_deg"), b.Num(id, "h_m")});
  }
  ASSERT_GE(located.size(), 2u);
  // The crs columns are cs2cs's conversion of the WGS 84 ones.
  const std::vector<Triple> xyh = Cs2cs("EPSG:4979", kUtm, llh);
  ASSERT_EQ(xyh.size(), located.size());
  for (size_t i = 0; i < located.size(); ++i) {
    EXPECT_NEAR(b.Num(located[i], "x_crs"), xyh[i][0], 1e-3) << located[i];
    EXPECT_NEAR(b.Num(located[i], "y_crs"), xyh[i][1], 1e-3) << located[i];
    EXPECT_NEAR(b.Num(located[i], "h_crs"), xyh[i][2], 1e-3) << located[i];
  }
  // points.csv: the input columns of the twin, then the WGS 84 ones.
  const std::string points = ReadFile(s.path + "/geo_utm/points.csv");
  EXPECT_EQ(points.rfind("point_id,role,x_crs,y_crs,h_crs,sigma_e_m,sigma_n_m,sigma_u_m,"
                         "lat_deg,lon_deg,h_m,x_m,",
                         0),
            0u)
      << points;
}

TEST(CrsAppTest, ValidateNamesTheSystemAndTheUndulationRangeOfCs2cs) {
  Scratch s;
  MakeCrsTwin(kCampaign, kUtm, s.path + "/utm");
  const testing::CommandResult r = RunBoresight("validate --dataset=" + s.path + "/utm");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("reference systems: points.csv in crs.txt 'EPSG:32636+5773' (WGS "
                       "84 / UTM zone 36N + EGM96 height), converted to WGS 84"),
            std::string::npos)
      << r.out;
  // N = h - H at the points with a position, by cs2cs.
  const Csv points = ReadCsv(kCampaign + "/points.csv");
  std::vector<Triple> llh;
  for (const auto& [id, row] : points.rows)
    if (!row.at("lat_deg").empty())
      llh.push_back(
          {points.Num(id, "lat_deg"), points.Num(id, "lon_deg"), points.Num(id, "h_m")});
  ASSERT_GE(llh.size(), 3u);
  const std::vector<Triple> llH = Cs2cs("EPSG:4979", "EPSG:4326+5773", llh);
  ASSERT_EQ(llH.size(), llh.size());
  double lo = 1e9, hi = -1e9;
  for (size_t i = 0; i < llh.size(); ++i) {
    lo = std::min(lo, llh[i][2] - llH[i][2]);
    hi = std::max(hi, llh[i][2] - llH[i][2]);
  }
  EXPECT_GT(lo, 20.0) << "EGM96 lies some 27 m above the ellipsoid there";
  char line[160];
  std::snprintf(
      line, sizeof(line),
      "  geoid undulation (h_m - h_crs) at the %zu point(s) with a position: %.3f "
      "to %.3f m\n",
      llh.size(), lo, hi);
  EXPECT_NE(r.out.find(line), std::string::npos) << line << "\n" << r.out;
  // The WGS 84 set's summary has no such lines.
  EXPECT_EQ(RunBoresight("validate --dataset=" + kCampaign).out.find("reference systems"),
            std::string::npos);
}

// A tilted plane of ellipsoidal heights over the campaign's region, in UTM metres.
double PlaneH(double e, double n) {
  return 50.0 + 0.02 * (e - 285000.0) - 0.015 * (n - 5543000.0);
}

// The plane as a DEM of EGM96 heights (H = h - N, N by cs2cs at each post), written as
// an ASCII grid and turned into a GeoTIFF by gdal_translate: 31 x 31 posts 400 m apart.
std::string WriteDem(const std::string& dir) {
  constexpr int kN = 31;
  constexpr double kE0 = 279000, kN0 = 5537000, kStep = 400;
  std::vector<Triple> posts;
  for (int r = 0; r < kN; ++r)
    for (int c = 0; c < kN; ++c)
      posts.push_back({kE0 + c * kStep, kN0 + (kN - 1 - r) * kStep, 0.0});
  // The ellipsoidal height of H = 0 at each post: the undulation N.
  const std::vector<Triple> geoid = Cs2cs(kUtm, "EPSG:4979", posts);
  std::ostringstream asc;
  asc.precision(12);
  asc << "ncols " << kN << "\nnrows " << kN << "\nxllcorner " << kE0 - kStep / 2
      << "\nyllcorner " << kN0 - kStep / 2 << "\ncellsize " << kStep << "\n";
  for (size_t i = 0; i < posts.size(); ++i)
    asc << PlaneH(posts[i][0], posts[i][1]) - geoid.at(i)[2]
        << ((i + 1) % kN == 0 ? "\n" : " ");
  io::testing::WriteWholeFile(dir + "/dem.asc", asc.str());
  RunTool("gdal_translate -q -ot Float64 -of GTiff -a_srs " + std::string(kUtm) + " " +
          dir + "/dem.asc " + dir + "/dem.tif");
  return dir + "/dem.tif";
}

TEST(DemAppTest, SingleImageObjectsLieOnTheDemSurface) {
  Scratch s;
  const std::string dem = WriteDem(s.path);
  Georef(s, kCampaign, s.path + "/geo",
         "--method=single --single_solver=closed_form --height_source=dem:" + dem);
  const Csv objects = ReadCsv(s.path + "/geo/objects.csv");
  std::vector<std::string> located;
  std::vector<Triple> llh;
  for (const auto& [id, row] : objects.rows)
    if (row.at("located") == "1") {
      located.push_back(id);
      llh.push_back({objects.Num(id, "lat_deg"), objects.Num(id, "lon_deg"),
                     objects.Num(id, "h_m")});
      EXPECT_EQ(row.at("height_source"), "terrain") << id;
    }
  ASSERT_GE(located.size(), 2u);
  const std::vector<Triple> en = Cs2cs("EPSG:4979", "EPSG:32636", llh);
  ASSERT_EQ(en.size(), located.size());
  double h_min = 1e9, h_max = -1e9;
  for (size_t i = 0; i < located.size(); ++i) {
    // The DEM interpolates the plane exactly and the geoid bilinearly over 400 m
    // (well below 1 mm); the closed form settles the height to 0.1 mm.
    EXPECT_NEAR(llh[i][2], PlaneH(en[i][0], en[i][1]), 1e-3) << located[i];
    EXPECT_NEAR(objects.Num(located[i], "height_used_m"), llh[i][2], 1e-3) << located[i];
    h_min = std::min(h_min, llh[i][2]);
    h_max = std::max(h_max, llh[i][2]);
  }
  EXPECT_GT(h_max - h_min, 1.0) << "the objects should sit on different heights";
}

TEST(DemAppTest, DemSigmaEntersTheCovariance) {
  Scratch s;
  const std::string dem = WriteDem(s.path);
  double sd_u[2] = {0, 0};
  const char* sigmas[2] = {"0.5", "20"};
  for (int k = 0; k < 2; ++k) {
    const std::string out = s.path + "/geo" + std::to_string(k);
    Georef(s, kCampaign, out,
           "--method=single --height_source=dem:" + dem + " --dem_sigma_m=" + sigmas[k]);
    const Csv objects = ReadCsv(out + "/objects.csv");
    EXPECT_EQ(objects.Num("O1", "height_sigma_m"), std::stod(sigmas[k]));
    sd_u[k] = objects.Num("O1", "sd_u_m");
  }
  EXPECT_LE(sd_u[0], 0.5 + 1e-9);
  EXPECT_GT(sd_u[1], 4 * sd_u[0]);
}

}  // namespace
}  // namespace boresight
