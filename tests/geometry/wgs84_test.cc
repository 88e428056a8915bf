// WGS 84: ECEF <-> geodetic round trip below 1e-9 m; ENU basis; height gradient = up.
#include "ba/geometry/wgs84.h"

#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Dense>

namespace boresight {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(Wgs84Test, RoundTripBelowANanometre) {
  // Each coordinate within 1e-9 m on the ground (-400 m .. 9 km; one ulp of 6.4e6 m is
  // 0.93e-9 m, so this is the last bit); at orbit height (7e6 m) within 3 ulp.
  for (double lat : {-90.0, -50.0, 0.0, 1e-7, 50.0, 89.999, 90.0}) {
    for (double lon : {-179.9, 0.0, 30.0, 180.0}) {
      for (double h : {-400.0, 0.0, 40.0, 9000.0, 670e3}) {
        const Eigen::Vector3d x = EcefFromGeodetic({lat * kDeg, lon * kDeg, h});
        const Eigen::Vector3d back = EcefFromGeodetic(GeodeticFromEcef(x));
        EXPECT_LT((back - x).lpNorm<Eigen::Infinity>(), h < 1e5 ? 1e-9 : 2.8e-9) << lat << " " << lon << " " << h;
      }
    }
  }
}

TEST(Wgs84Test, KnownPoints) {
  const Eigen::Vector3d equator = EcefFromGeodetic({0, 0, 0});
  EXPECT_NEAR(equator.x(), kWgs84A, 1e-9);
  const Eigen::Vector3d pole = EcefFromGeodetic({90 * kDeg, 0, 0});
  EXPECT_NEAR(pole.z(), kWgs84B, 1e-9);
}

TEST(Wgs84Test, EnuIsRightHandedAndUpIsTheHeightGradient) {
  const double lat = 50 * kDeg, lon = 30 * kDeg;
  const Eigen::Matrix3d m = EcefFromEnu(lat, lon);
  EXPECT_LT((m.transpose() * m - Eigen::Matrix3d::Identity()).norm(), 1e-15);
  EXPECT_NEAR(m.determinant(), 1.0, 1e-15);
  const Eigen::Vector3d x = EcefFromGeodetic({lat, lon, 100.0});
  // 1 m steps: the height is exact to ~1e-9 m, so a mm step would leave 1e-6 of noise;
  // the curvature term of a central difference is ~h^2 / R^2, far below the tolerance.
  const double h = 1.0;
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d[k] = h;
    const double grad = (GeodeticHeight(x + d) - GeodeticHeight(x - d)) / (2 * h);
    EXPECT_NEAR(grad, m(k, 2), 1e-8);
  }
  // North points to increasing latitude.
  const Geodetic moved = GeodeticFromEcef(x + 10.0 * m.col(1));
  EXPECT_GT(moved.lat_rad, lat);
}

}  // namespace
}  // namespace boresight
