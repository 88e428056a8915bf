// crs.txt sets (FLIGHT-DATA.md "Coordinates in other reference systems") against PROJ's
// own client cs2cs: the geoid undulation at test points, a UTM + EGM96 twin of the good
// set read into the same WGS 84 points, the writer's round trip, and the refusals of a
// system PROJ cannot parse and of a geoid grid it cannot find.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>

#include "io/crs_transform.h"
#include "io/image_set_io.h"
#include "tests/io/gis_tools.h"
#include "tests/io/test_dirs.h"

namespace boresight::io {
namespace {

using testing::Cs2cs;
using testing::DataDir;
using testing::MakeCrsTwin;
using testing::ReadWholeFile;
using testing::ScratchDir;
using testing::Triple;

// The good set's region (zone 31N, across the equator), Cairo (zone 36N, the FLIGHT-DATA
// example EPSG:32636+5773) and Cape Town: undulations of +17, +15 and +32 m.
const std::vector<Triple> kLatLon0 = {
    {0.005, 0.001, 0.0}, {30.05, 31.25, 0.0}, {-33.9, 18.4, 0.0}};

TEST(CrsTransformTest, GeoidUndulationAgreesWithCs2cs) {
  std::string error;
  const auto crs = CrsTransform::Create("EPSG:4326+5773", "", &error);
  ASSERT_NE(crs, nullptr) << error;
  EXPECT_TRUE(crs->has_vertical());
  // cs2cs: the EGM96 height of the ellipsoid point is -N.
  const std::vector<Triple> by_cs2cs = Cs2cs("EPSG:4979", "EPSG:4326+5773", kLatLon0);
  ASSERT_EQ(by_cs2cs.size(), kLatLon0.size());
  for (size_t i = 0; i < kLatLon0.size(); ++i) {
    double lat = 0, lon = 0, h = 0;
    // An orthometric height 0 is the geoid: its ellipsoidal height is N.
    ASSERT_TRUE(crs->ToWgs84(kLatLon0[i][1], kLatLon0[i][0], 0.0, &lat, &lon, &h, &error))
        << error;
    // cs2cs prints 9 decimals; the same grid, bilinear both ways.
    EXPECT_NEAR(h, -by_cs2cs[i][2], 1e-6) << i;
    EXPECT_GT(std::fabs(h), 10.0) << "a zero undulation is the silent fallback";
    EXPECT_NEAR(lat, kLatLon0[i][0], 1e-12);
    EXPECT_NEAR(lon, kLatLon0[i][1], 1e-12);
  }
}

TEST(CrsTransformTest, UtmRoundTripAgreesWithCs2cs) {
  std::string error;
  const auto crs = CrsTransform::Create("EPSG:32631+5773", "", &error);
  ASSERT_NE(crs, nullptr) << error;
  EXPECT_EQ(crs->vertical_unit(), "metre");
  EXPECT_EQ(crs->vertical_unit_m(), 1.0);
  const std::vector<Triple> llh = {{0.01, -0.005, 120.0}, {-0.015, 0.01, 95.5}};
  const std::vector<Triple> xyh = Cs2cs("EPSG:4979", "EPSG:32631+5773", llh);
  ASSERT_EQ(xyh.size(), llh.size());
  for (size_t i = 0; i < llh.size(); ++i) {
    double x = 0, y = 0, h = 0, lat = 0, lon = 0, h_m = 0;
    ASSERT_TRUE(crs->FromWgs84(llh[i][0], llh[i][1], llh[i][2], &x, &y, &h, &error));
    EXPECT_NEAR(x, xyh[i][0], 1e-6);  // m; cs2cs prints 9 decimals
    EXPECT_NEAR(y, xyh[i][1], 1e-6);
    EXPECT_NEAR(h, xyh[i][2], 1e-6);
    ASSERT_TRUE(crs->ToWgs84(x, y, h, &lat, &lon, &h_m, &error));
    EXPECT_NEAR(lat, llh[i][0], 1e-11);  // deg: 1 um
    EXPECT_NEAR(lon, llh[i][1], 1e-11);
    EXPECT_NEAR(h_m, llh[i][2], 1e-6);
  }
}

TEST(CrsTransformTest, MissingGeoidGridIsNamed) {
  // EGM2008 (EPSG:3855) needs us_nga_egm08_25.tif, which proj-data does not ship.
  if (std::filesystem::exists("/usr/share/proj/us_nga_egm08_25.tif"))
    GTEST_SKIP() << "this machine has the EGM2008 grid";
  std::string error;
  EXPECT_EQ(CrsTransform::Create("EPSG:32631+3855", "", &error), nullptr);
  EXPECT_EQ(error,
            "expected the grid 'us_nga_egm08_25.tif' that PROJ needs from 'WGS 84 / UTM "
            "zone 31N + EGM2008 height' to WGS 84 installed (proj-data; the network is "
            "off), found it missing");
}

TEST(CrsTransformTest, UnparsableSystemIsNamed) {
  std::string error;
  EXPECT_EQ(CrsTransform::Create("EPSG:32631+57730", "", &error), nullptr);
  EXPECT_NE(error.find("'EPSG:32631+57730'"), std::string::npos) << error;
  EXPECT_EQ(CrsTransform::Create("EPSG:4326", "EPSG:4326", &error), nullptr);
  EXPECT_EQ(error, "expected a vertical reference system PROJ knows, found 'EPSG:4326'");
}

TEST(CrsImageSetTest, UtmTwinReadsAsTheWgs84Set) {
  ScratchDir scratch("crs_twin");
  const std::string twin = scratch.path() + "/utm";
  MakeCrsTwin(DataDir() + "/good", "EPSG:32631+5773", twin);
  ImageSet wgs84, utm;
  std::string error;
  ASSERT_TRUE(ReadImageSet(DataDir() + "/good", &wgs84, &error)) << error;
  ASSERT_TRUE(ReadImageSet(twin, &utm, &error)) << error;
  EXPECT_EQ(utm.crs, "EPSG:32631+5773");
  EXPECT_TRUE(wgs84.crs.empty());
  ASSERT_EQ(utm.points.size(), wgs84.points.size());
  for (size_t k = 0; k < utm.points.size(); ++k) {
    const Point &a = wgs84.points[k], &b = utm.points[k];
    ASSERT_EQ(a.has_position, b.has_position) << a.id;
    EXPECT_EQ(b.crs_xyh.has_value(), b.has_position) << a.id;
    EXPECT_FALSE(a.crs_xyh.has_value());
    if (!a.has_position) continue;
    // Through cs2cs (9 decimals) and back through the reader: well below 1 mm.
    EXPECT_LT((a.EcefM() - b.EcefM()).norm(), 1e-5) << a.id;
    EXPECT_EQ(a.sigma_u_m, b.sigma_u_m);
  }
}

TEST(CrsImageSetTest, WriterKeepsTheSystemAndItsColumns) {
  ScratchDir scratch("crs_write");
  const std::string twin = scratch.path() + "/utm", copy = scratch.path() + "/copy";
  MakeCrsTwin(DataDir() + "/good", "EPSG:32631+5773", twin);
  ImageSet set, again;
  std::string error;
  ASSERT_TRUE(ReadImageSet(twin, &set, &error)) << error;
  std::filesystem::create_directories(copy);
  ASSERT_TRUE(WriteImageSet(set, copy, &error)) << error;
  EXPECT_EQ(ReadWholeFile(copy + "/crs.txt"), "EPSG:32631+5773\n");
  ASSERT_TRUE(ReadImageSet(copy, &again, &error)) << error;
  ASSERT_EQ(again.points.size(), set.points.size());
  for (size_t k = 0; k < set.points.size(); ++k) {
    EXPECT_EQ(again.points[k].crs_xyh, set.points[k].crs_xyh);
    EXPECT_EQ(again.points[k].lat_deg, set.points[k].lat_deg);
    EXPECT_EQ(again.points[k].h_m, set.points[k].h_m);
  }
  const std::string points = ReadWholeFile(copy + "/points.csv");
  EXPECT_EQ(points.rfind("point_id,role,x_crs,y_crs,h_crs,", 0), 0u) << points;
}

}  // namespace
}  // namespace boresight::io
