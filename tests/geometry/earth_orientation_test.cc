// C_JI(t) from ERFA: its absolute value against the SOFA cookbook's published example;
// over one second it turns about the pole by the Earth rotation rate; EOP table
// interpolation; UT1-UTC enters as a rotation about the pole.
#include "ba/geometry/earth_orientation.h"

#include <erfa.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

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

// The worked example of the IAU SOFA Board, "SOFA Tools for Earth Attitude" (the SOFA
// cookbook), section 5.5 "IAU 2006/2000A, CIO based, using classical angles": 2007 April
// 5, 12:00:00 UTC, UT1-UTC = -0.072073685 s, xp = 0.0349282", yp = 0.4833163", CIP
// offsets dX06 = +0.1750 mas, dY06 = -0.2259 mas. It prints, to 15 decimals, the
// celestial-to-terrestrial matrix GCRS -> ITRS ([TRS] = RPOM R3(ERA) RC2I [CRS]: the
// direction of our C_JI, v_J = C_JI v_I) and the same without polar motion, GCRS -> TIRS
// (RPOM left out, and with it the TIO locator s' that RPOM carries). Values as
// transcribed by public reimplementations that test against them (brahe in Rust; Tudat
// in C++, whose SOFA-computed matrices agree to 1e-15); the cookbook's own sequence of
// calls, run on ERFA 2.0 with the offsets, reproduces them to 3e-15.
constexpr double kCookbookGcrsToTirs[3][3] = {
    {+0.973104317573127, +0.230363826247709, -0.000703332818845},
    {-0.230363798804182, +0.973104570735574, +0.000120888549586},
    {+0.000712264729599, +0.000044385250426, +0.999999745354420}};
constexpr double kCookbookGcrsToItrs[3][3] = {
    {+0.973104317697535, +0.230363826239128, -0.000703163482198},
    {-0.230363800456037, +0.973104570632801, +0.000118545366625},
    {+0.000711560162668, +0.000046626403995, +0.999999745754024}};
constexpr double kArcsecToRad = M_PI / 648000.0;
constexpr double kCookbookDx = 0.1750e-3 * kArcsecToRad;
constexpr double kCookbookDy = -0.2259e-3 * kArcsecToRad;

Eigen::Matrix3d ToEigen(const double m[3][3]) {
  Eigen::Matrix3d e;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) e(i, j) = m[i][j];
  return e;
}

// CelestialToTerrestrial takes no CIP offsets: its pole is the IAU 2006/2000A model's,
// the cookbook's is moved by (dX, dY). That turns every axis by at most hypot(dX, dY) =
// 1.39e-9 rad, so the matrices differ by up to that. To first order the move is
// RC2I -> RC2I + D, D = [0 0 -dX; 0 0 -dY; dX dY 0] (RC2I ~ I + [0 0 -X; 0 0 -Y; X Y 0]),
// and C (I + D) differs from C + RPOM R3(ERA) D by |RC2I - I| |D| (X = 7.1e-4 rad:
// ~1e-12); the second-order terms X dX are of the same size.
Eigen::Matrix3d WithCookbookCipOffsets(const Eigen::Matrix3d& c) {
  Eigen::Matrix3d d = Eigen::Matrix3d::Zero();
  d(0, 2) = -kCookbookDx;
  d(1, 2) = -kCookbookDy;
  d(2, 0) = kCookbookDx;
  d(2, 1) = kCookbookDy;
  return c * (Eigen::Matrix3d::Identity() + d);
}

TEST(EarthOrientationTest, MatchesTheSofaCookbookExample) {
  const UtcTime t = Time("2007-04-05T12:00:00Z");
  EarthOrientation eop;
  eop.ut1_utc_s = -0.072073685;
  eop.xp_rad = 0.0349282 * kArcsecToRad;
  eop.yp_rad = 0.4833163 * kArcsecToRad;
  const Eigen::Matrix3d c_ji = CelestialToTerrestrial(t, eop);
  const Eigen::Matrix3d published = ToEigen(kCookbookGcrsToItrs);
  // As computed, without the CIP offsets: within the 1.39e-9 they turn the axes
  // (measured 1.26e-9). A wrong sign or swap of xp, yp moves elements by 3e-7 to 5e-6, a
  // transpose by 0.46, UTC for UT1 by 5e-6.
  EXPECT_LT((c_ji - published).cwiseAbs().maxCoeff(), 1.5e-9) << c_ji;
  // With the offsets applied to first order: to the remainder, ~|RC2I - I| |D| = 1e-12
  // (measured 4.0e-13).
  EXPECT_LT((WithCookbookCipOffsets(c_ji) - published).cwiseAbs().maxCoeff(), 3e-12)
      << c_ji;

  // Zero polar motion still leaves RPOM = R3(s'), the TIO locator s' = -47 uas t (t in
  // Julian centuries of TT since J2000; IERS Conventions 2010, eq. 5.13): -1.65e-11 rad
  // here, which the TIRS matrix leaves out (left in, the residual is 1.57e-11, against
  // 4.0e-13 with it taken out). TT = UTC + 33 s + 32.184 s.
  const double t_tt = (2454195.5 + (43200.0 + 65.184) / 86400.0 - 2451545.0) / 36525.0;
  const double s_prime = -47e-6 * kArcsecToRad * t_tt;
  Eigen::Matrix3d r3;  // R3(s'), a frame rotation as in RPOM
  r3 << std::cos(s_prime), std::sin(s_prime), 0, -std::sin(s_prime), std::cos(s_prime), 0,
      0, 0, 1;
  EarthOrientation no_polar_motion;
  no_polar_motion.ut1_utc_s = eop.ut1_utc_s;
  const Eigen::Matrix3d c_ti =
      r3.transpose() * CelestialToTerrestrial(t, no_polar_motion);
  EXPECT_LT(
      (WithCookbookCipOffsets(c_ti) - ToEigen(kCookbookGcrsToTirs)).cwiseAbs().maxCoeff(),
      3e-12)
      << c_ti;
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

// finals2000A's rows of 2016-12-31 and 2017-01-01 (tests/data/iers/): UT1-UTC steps
// from -0.4077601 s to +0.5912821 s at the leap second (TAI-UTC 36 s -> 37 s). At noon
// of the 31st, UT1-UTC is (about) the mean of UT1-TAI (-36.4077601 and -36.4087179 s)
// plus the 36 s of that day: -0.408239 s, where interpolating UT1-UTC itself would give
// +0.0918.
TEST(EarthOrientationTest, TableInterpolatesUt1MinusTaiAcrossALeapSecond) {
  const EopTable table({{57753.0, "2016-12-31", -0.4077601, 0.081400, 0.263094},
                        {57754.0, "2017-01-01", 0.5912821, 0.080504, 0.263145},
                        {57755.0, "2017-01-02", 0.5901752, 0.080285, 0.263605}});
  EarthOrientation eop;
  std::string error;
  ASSERT_TRUE(table.At(Time("2016-12-31T12:00:00Z"), &eop, &error)) << error;
  // That day has 86401 s (ERFA's quasi-JD), so its noon is 43200/86401 of it.
  const double f = 43200.0 / 86401.0;
  EXPECT_NEAR(eop.ut1_utc_s, -36.4077601 + f * (-36.4087179 + 36.4077601) + 36, 1e-12);
  EXPECT_NEAR(eop.ut1_utc_s, -0.408239, 1e-8);
  EXPECT_NEAR(eop.xp_rad, (0.081400 + f * (0.080504 - 0.081400)) * M_PI / 648000.0,
              1e-16);
  // Just before the step UT1-UTC approaches 0.5912821 - 1 s; at midnight it is the row.
  ASSERT_TRUE(table.At(Time("2016-12-31T23:59:59Z"), &eop, &error)) << error;
  EXPECT_NEAR(eop.ut1_utc_s, 0.5912821 - 1.0, 1e-5);
  ASSERT_TRUE(table.At(Time("2017-01-01T00:00:00Z"), &eop, &error)) << error;
  EXPECT_NEAR(eop.ut1_utc_s, 0.5912821, 1e-12);
  // An interval without a leap second interpolates UT1-UTC itself, as before.
  ASSERT_TRUE(table.At(Time("2017-01-01T06:00:00Z"), &eop, &error)) << error;
  EXPECT_NEAR(eop.ut1_utc_s, 0.5912821 + 0.25 * (0.5901752 - 0.5912821), 1e-12);
}

// docs/flight-data.md: TEME (the frame of SGP4) is a true-of-date frame; read as GCRS it
// would be off by the precession and nutation since J2000, the angle of ERFA's
// IAU 2006/2000A bias-precession-nutation matrix: 0.3 to 0.4 deg on 2026-06-21.
TEST(EarthOrientationTest, TrueOfDateIsAThirdOfADegreeFromGcrsIn2026) {
  double tt1, tt2, rnpb[3][3];
  UtcToTt(Time("2026-06-21T10:00:00Z"), &tt1, &tt2);
  eraPnm06a(tt1, tt2, rnpb);
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = rnpb[i][j];
  const double angle_deg = Eigen::AngleAxisd(m).angle() * 180.0 / M_PI;
  EXPECT_GT(angle_deg, 0.3);
  EXPECT_LT(angle_deg, 0.4);
}

}  // namespace
}  // namespace boresight
