// Orbit placement and pointing geometry: over the target at t0, circular, the stated
// inclination, and the pitch solve hitting its pitch.
#include "ba/sim/orbit.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "ba/model/units.h"
#include "ba/sim/pointing.h"

namespace boresight {
namespace {

UtcTime Epoch() {
  UtcTime t;
  std::string error;
  EXPECT_TRUE(ParseIsoUtc("2026-06-21T10:00:00Z", &t, &error)) << error;
  return t;
}

class OrbitTest : public ::testing::TestWithParam<bool> {};

TEST_P(OrbitTest, OverTheTargetAtTheEpoch) {
  const bool ascending = GetParam();
  const Geodetic target{50.0 * kDegToRad, 30.0 * kDegToRad, 0.0};
  CircularOrbit orbit;
  std::string error;
  ASSERT_TRUE(PlaceOrbitOverTarget(Epoch(), {}, target, 670e3, 97.9 * kDegToRad,
                                   ascending, &orbit, &error))
      << error;
  const EarthFixedState s = StateAt(orbit, Epoch(), {});
  const Geodetic g = GeodeticFromEcef(s.r_j);
  EXPECT_NEAR(g.lat_rad, target.lat_rad, 1e-12);
  EXPECT_NEAR(g.lon_rad, target.lon_rad, 1e-12);
  EXPECT_NEAR(g.h_m, 670e3, 1e-6);
  // Heading north when ascending, south when descending.
  const Eigen::Vector3d north = EcefFromEnu(target.lat_rad, target.lon_rad).col(1);
  EXPECT_EQ(s.v_j.dot(north) > 0.0, ascending);
  // Inclination: the orbit normal in I makes 97.9 deg with the pole.
  Eigen::Vector3d r, v;
  orbit.InertialState(1234.5, &r, &v);
  EXPECT_NEAR(std::acos(r.cross(v).normalized().z()), 97.9 * kDegToRad, 1e-12);
  EXPECT_NEAR(r.norm(), orbit.radius_m, 1e-6);
  EXPECT_NEAR(r.dot(v), 0.0, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(Passes, OrbitTest, ::testing::Bool());

TEST(OrbitTest, EarthRelativeVelocityMatchesFiniteDifference) {
  CircularOrbit orbit;
  std::string error;
  ASSERT_TRUE(PlaceOrbitOverTarget(Epoch(), {}, {0.87, 0.5, 0.0}, 670e3, 97.9 * kDegToRad,
                                   false, &orbit, &error));
  const EarthFixedState a = StateAt(orbit, AddSeconds(Epoch(), -0.5), {});
  const EarthFixedState b = StateAt(orbit, AddSeconds(Epoch(), 0.5), {});
  const EarthFixedState c = StateAt(orbit, Epoch(), {});
  // Central difference over 1 s: error ~ |a| / 24 = 0.3 m/s for 7.4 m/s^2.
  EXPECT_LT((b.r_j - a.r_j - c.v_j).norm(), 0.5);
}

TEST(OrbitTest, UnreachableTargetRejected) {
  CircularOrbit orbit;
  std::string error;
  EXPECT_FALSE(PlaceOrbitOverTarget(Epoch(), {}, {85.0 * kDegToRad, 0.0, 0.0}, 670e3,
                                    97.9 * kDegToRad, true, &orbit, &error));
  EXPECT_NE(error.find("declination"), std::string::npos);
}

TEST(PointingTest, PitchSolveAndAimedFrame) {
  CircularOrbit orbit;
  std::string error;
  const Geodetic target{50.0 * kDegToRad, 30.0 * kDegToRad, 0.0};
  ASSERT_TRUE(PlaceOrbitOverTarget(Epoch(), {}, target, 670e3, 97.9 * kDegToRad, false,
                                   &orbit, &error));
  const Eigen::Vector3d aim = EcefFromGeodetic(target);
  auto state_at = [&](double dt) { return StateAt(orbit, AddSeconds(Epoch(), dt), {}); };
  EXPECT_NEAR(PitchTo(state_at(0.0), aim), 0.0, 1e-9);
  for (double pitch_deg : {25.0, 2.5, -2.5, -25.0}) {
    double dt;
    ASSERT_TRUE(
        SolveTimeForPitch(state_at, aim, pitch_deg * kDegToRad, 300.0, &dt, &error));
    EXPECT_EQ(dt<0.0, pitch_deg> 0.0) << "forward pitch comes before overflight";
    const EarthFixedState s = state_at(dt);
    EXPECT_NEAR(PitchTo(s, aim) * kRadToDeg, pitch_deg, 1e-9);
    const Eigen::Matrix3d c_jk = CameraAimedAt(s, aim);
    EXPECT_LT((c_jk.transpose() * c_jk - Eigen::Matrix3d::Identity()).norm(), 1e-14);
    EXPECT_NEAR(c_jk.determinant(), 1.0, 1e-14);
    // The look direction -k3 goes to the aim point; k1 is along the motion.
    EXPECT_NEAR((-c_jk.col(2)).dot((aim - s.r_j).normalized()), 1.0, 1e-14);
    EXPECT_GT(c_jk.col(0).dot(s.v_j),
              0.95 * s.v_j.norm() * std::cos(pitch_deg * kDegToRad));
  }
  double dt;
  EXPECT_FALSE(SolveTimeForPitch(state_at, aim, 80.0 * kDegToRad, 300.0, &dt, &error));
}

}  // namespace
}  // namespace boresight
