// The terrain grid with a frame (a DEM's own axes, as io/dem_io.h builds it) and with
// no-data posts: the same bilinear interpolation on the frame's axes plus its height
// offset; a no-data post is named when it carries weight and ignored when it does not.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "ba/georef/terrain.h"
#include "ba/model/units.h"

namespace boresight {
namespace {

// An affine stand-in for a projection: north = 1000 lat_deg, east = 2000 lon_deg (m),
// and the raster's height 0 lying 5 m above the ellipsoid.
class AffineFrame : public TerrainFrame {
 public:
  bool FromGeodetic(double lat_rad, double lon_rad, double* north, double* east,
                    double* zero_height_m, std::string*) const override {
    *north = 1000.0 * lat_rad * kRadToDeg;
    *east = 2000.0 * lon_rad * kRadToDeg;
    *zero_height_m = 5.0;
    return true;
  }
};

TerrainGrid FramedGrid() {
  TerrainGrid g;
  g.lat0_rad = 0.0;  // the raster's northing of its southern row, m
  g.lon0_rad = 0.0;  // easting of its western column, m
  g.dlat_rad = 100.0;
  g.dlon_rad = 200.0;
  g.n_lat = 2;
  g.n_lon = 3;
  g.heights_m = {0.0, 10.0, 20.0, 30.0, 40.0, 50.0};  // H = east / 20 + north * 0.3
  g.frame = std::make_shared<AffineFrame>();
  g.name = "dem.tif";
  return g;
}

TEST(TerrainFrameTest, InterpolatesOnTheFramesAxesAndAddsItsOffset) {
  const TerrainGrid g = FramedGrid();
  std::string error;
  double h = 0.0;
  // lat 0.05 deg -> north 50 m, lon 0.1 deg -> east 200 m: H = 10 + 15 = 25, h = 30.
  ASSERT_TRUE(g.HeightAt(0.05 * kDegToRad, 0.1 * kDegToRad, &h, &error)) << error;
  EXPECT_NEAR(h, 30.0, 1e-9);
  EXPECT_FALSE(g.HeightAt(0.05 * kDegToRad, 0.25 * kDegToRad, &h, &error));
  EXPECT_EQ(error,
            "point at lat 0.050000, lon 0.250000 deg: expected it on the DEM dem.tif (posts "
            "x 0.000000 to 400.000000, y 0.000000 to 100.000000), found x 500.000000, y "
            "50.000000, off the raster");
}

TEST(TerrainFrameTest, ANoDataPostIsNamedOnlyWhereItCarriesWeight) {
  TerrainGrid g = FramedGrid();
  g.heights_m[2] = std::nan("");  // south-east post, x 400, y 0
  std::string error;
  double h = 0.0;
  // In the western cell the post has no weight.
  ASSERT_TRUE(g.HeightAt(0.05 * kDegToRad, 0.05 * kDegToRad, &h, &error)) << error;
  EXPECT_NEAR(h, 5.0 + 5.0 + 15.0, 1e-9);
  // On the shared edge (east 200 m) it has weight 0 too.
  ASSERT_TRUE(g.HeightAt(0.05 * kDegToRad, 0.1 * kDegToRad, &h, &error)) << error;
  EXPECT_TRUE(std::isfinite(h));
  EXPECT_FALSE(g.HeightAt(0.05 * kDegToRad, 0.15 * kDegToRad, &h, &error));
  EXPECT_EQ(error,
            "point at lat 0.050000, lon 0.150000 deg: expected heights at the posts of its "
            "cell of the DEM dem.tif, found no data at post x 400.000000, y 0.000000");
}

}  // namespace
}  // namespace boresight
