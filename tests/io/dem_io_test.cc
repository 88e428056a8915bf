// ReadDem on rasters GDAL writes inside the test (gdal_translate from an ASCII grid):
// the posts' order (south row first), the band's scale, offset and no-data value, the
// vertical system (EGM96 heights become ellipsoidal with cs2cs's undulation), and the
// refusals of a raster that states no vertical system.
#include "io/dem_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ba/model/units.h"
#include "tests/io/gis_tools.h"
#include "tests/io/test_dirs.h"

namespace boresight::io {
namespace {

using testing::Cs2cs;
using testing::RunTool;
using testing::ScratchDir;
using testing::WriteWholeFile;

// 3 x 2 posts 0.01 deg apart, centred on (lat 0, lon 0) and (lat 0.01, ...), one of
// them the no-data value.
std::string WriteGrid(const std::string& dir) {
  WriteWholeFile(dir + "/g.asc",
                 "ncols 3\nnrows 2\nxllcorner -0.005\nyllcorner -0.005\ncellsize 0.01\n"
                 "NODATA_value -9999\n"
                 "10 20 -9999\n"
                 "40 50 60\n");
  return dir + "/g.asc";
}

TEST(DemIoTest, PostsScaleOffsetAndNoDataOfAGeoTiff) {
  ScratchDir s("dem_io");
  const std::string asc = WriteGrid(s.path()), tif = s.path() + "/g.tif";
  RunTool(
      "gdal_translate -q -of GTiff -a_srs EPSG:4326+5773 -a_scale 0.5 -a_offset 100 " +
      asc + " " + tif);
  TerrainGrid g;
  std::string error;
  ASSERT_TRUE(ReadDem(tif, DemVertical::kUnstated, &g, &error)) << error;
  ASSERT_EQ(g.n_lat, 2);
  ASSERT_EQ(g.n_lon, 3);
  EXPECT_NEAR(g.lat0_rad, 0.0, 1e-12);  // the southern row's centre, degrees here
  EXPECT_NEAR(g.lon0_rad, 0.0, 1e-12);
  EXPECT_NEAR(g.dlat_rad, 0.01, 1e-12);
  // South row first: 40 50 60, then 10 20 no-data; raw * 0.5 + 100.
  EXPECT_EQ(g.heights_m[0], 120.0);
  EXPECT_EQ(g.heights_m[2], 130.0);
  EXPECT_EQ(g.heights_m[3], 105.0);
  EXPECT_TRUE(std::isnan(g.heights_m[5]));
  // At the south-west post: its height plus the EGM96 undulation there (cs2cs: the
  // ellipsoidal height of the geoid point).
  double h = 0.0;
  ASSERT_TRUE(g.HeightAt(0.0, 0.0, &h, &error)) << error;
  const double n = Cs2cs("EPSG:4326+5773", "EPSG:4979", {{0.0, 0.0, 0.0}}).at(0)[2];
  EXPECT_NEAR(h, 120.0 + n, 1e-6);
  EXPECT_GT(n, 10.0);
  // Between the two western posts of the south row: bilinear, plus the undulation at
  // the point itself.
  ASSERT_TRUE(g.HeightAt(0.0, 0.005 * kDegToRad, &h, &error)) << error;
  const double n_mid = Cs2cs("EPSG:4326+5773", "EPSG:4979", {{0.0, 0.005, 0.0}}).at(0)[2];
  EXPECT_NEAR(h, 122.5 + n_mid, 1e-6);
  EXPECT_FALSE(g.HeightAt(0.01 * kDegToRad, 0.015 * kDegToRad, &h, &error));
  EXPECT_NE(error.find("found no data at post x 0.020000, y 0.010000"), std::string::npos)
      << error;
}

TEST(DemIoTest, AnUnstatedVerticalSystemNeedsTheFlag) {
  ScratchDir s("dem_io_vertical");
  const std::string asc = WriteGrid(s.path()), tif = s.path() + "/g.tif";
  RunTool("gdal_translate -q -of GTiff -a_srs EPSG:4326 " + asc + " " + tif);
  TerrainGrid g;
  std::string error;
  EXPECT_FALSE(ReadDem(tif, DemVertical::kUnstated, &g, &error));
  EXPECT_EQ(error, tif +
                       ": expected a vertical reference system, found none stated (give "
                       "--dem_vertical=ellipsoid|egm96)");
  ASSERT_TRUE(ReadDem(tif, DemVertical::kEllipsoid, &g, &error)) << error;
  double h = 0.0;
  ASSERT_TRUE(g.HeightAt(0.0, 0.0, &h, &error)) << error;
  EXPECT_NEAR(h, 40.0, 1e-9);  // WGS 84 ellipsoidal as it stands
  ASSERT_TRUE(ReadDem(tif, DemVertical::kEgm96, &g, &error)) << error;
  ASSERT_TRUE(g.HeightAt(0.0, 0.0, &h, &error)) << error;
  EXPECT_NEAR(h, 40.0 + Cs2cs("EPSG:4326+5773", "EPSG:4979", {{0.0, 0.0, 0.0}}).at(0)[2],
              1e-6);
}

}  // namespace
}  // namespace boresight::io
