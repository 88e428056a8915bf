// C_JI(t) from ERFA: over one second it turns about the pole by the Earth rotation rate;
// EOP table interpolation; UT1-UTC enters as a rotation about the pole.
#include "ba/geometry/earth_orientation.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "ba/geometry/rotation.h"

namespace boresight {
namespace {

// dERA/dUT1 = 2 pi 1.00273781191135448 / 86400 rad/s (IERS Conventions 2010, eq. 5.15).
constexpr double kEraRate = 2 * M_PI * 1.00273781191135448 / 86400.0;

UtcTime Time(const char* iso) {
  UtcTime t;
  std::string error;
  EXPECT_TRUE(ParseIsoUtc(iso, &t, &error)) << error;
  return t;
}

TEST(EarthOrientationTest, OneSecondIsARotationAboutThePoleAtTheEarthRate) {
  const EarthOrientation eop;  // zero polar motion: the CIP is the ITRS z axis
  const UtcTime t = Time("2026-06-21T10:15:03.250000Z");
  const Eigen::Matrix3d c0 = CelestialToTerrestrial(t, eop);
  const Eigen::Matrix3d c1 = CelestialToTerrestrial(AddSeconds(t, 1.0), eop);
  const Eigen::Vector3d rotation = LogRotation(c1 * c0.transpose());
  // v_J = C_JI v_I, so a fixed inertial vector turns by -omega dt about z in J.
  const Eigen::Vector3d expected(0.0, 0.0, -kEraRate);
  EXPECT_LT((rotation - expected).norm(), 1e-9);
}

TEST(EarthOrientationTest, IsARotationMatrix) {
  const Eigen::Matrix3d c = CelestialToTerrestrial(Time("2000-01-01T12:00:00Z"), {});
  EXPECT_LT((c * c.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-14);
  EXPECT_NEAR(c.determinant(), 1.0, 1e-14);
}

TEST(EarthOrientationTest, Ut1OffsetIsEarthRotationAboutThePole) {
  const UtcTime t = Time("2026-06-21T10:15:03Z");
  EarthOrientation eop;
  eop.ut1_utc_s = 0.3;
  const Eigen::Matrix3d c0 = CelestialToTerrestrial(t, {});
  const Eigen::Matrix3d c1 = CelestialToTerrestrial(t, eop);
  const Eigen::Vector3d rotation = LogRotation(c1 * c0.transpose());
  EXPECT_NEAR(rotation.z(), -0.3 * kEraRate, 1e-13);
  EXPECT_NEAR(rotation.head<2>().norm(), 0.0, 1e-12);
}

TEST(EarthOrientationTest, TableInterpolatesLinearlyAndRefusesToExtrapolate) {
  EopRow a{61212.0, "2026-06-21", -0.10, 0.20, 0.40};
  EopRow b{61213.0, "2026-06-22", -0.12, 0.22, 0.38};
  const EopTable table({a, b});
  EarthOrientation eop;
  std::string error;
  ASSERT_TRUE(table.At(Time("2026-06-21T06:00:00Z"), &eop, &error)) << error;
  EXPECT_NEAR(eop.ut1_utc_s, -0.105, 1e-12);
  EXPECT_NEAR(eop.xp_rad, 0.205 * M_PI / 648000.0, 1e-15);
  EXPECT_NEAR(eop.yp_rad, 0.395 * M_PI / 648000.0, 1e-15);
  EXPECT_FALSE(table.At(Time("2026-06-23T00:00:01Z"), &eop, &error));
  EXPECT_NE(error.find("2026-06-22"), std::string::npos) << error;
  EXPECT_TRUE(EopTable().At(Time("2026-06-23T00:00:01Z"), &eop, &error));
  EXPECT_EQ(eop.ut1_utc_s, 0.0);
}

}  // namespace
}  // namespace boresight
