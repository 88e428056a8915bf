// ArgumentOfLatitude against the closed form of an orbit built from its elements:
// r = Rz(raan) Rx(i) [cos u, sin u, 0] with the velocity along d r / d u, over the four
// quadrants, prograde and retrograde; the neighbour-position form gives the same u; an
// equatorial orbit and parallel vectors are refused.
#include "ba/geometry/argument_of_latitude.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace boresight {
namespace {

Eigen::Vector3d OrbitPoint(double raan, double inclination, double u, double radius) {
  return Eigen::AngleAxisd(raan, Eigen::Vector3d::UnitZ()) *
         (Eigen::AngleAxisd(inclination, Eigen::Vector3d::UnitX()) *
          Eigen::Vector3d(radius * std::cos(u), radius * std::sin(u), 0.0));
}

TEST(ArgumentOfLatitudeTest, RecoversTheElementsU) {
  int cases = 0;
  for (double inclination : {0.3, 97.9 * M_PI / 180.0, 2.8})
    for (double raan : {0.0, 1.0, -2.5})
      for (double u : {0.0, 0.4, 1.9, 3.3, 5.0, 2 * M_PI - 1e-6}) {
        const Eigen::Vector3d r = OrbitPoint(raan, inclination, u, 7.04e6);
        const Eigen::Vector3d v = OrbitPoint(raan, inclination, u + M_PI / 2, 7.5e3);
        double got = -1.0;
        ASSERT_TRUE(ArgumentOfLatitude(r, v, &got));
        EXPECT_NEAR(std::remainder(got - u, 2 * M_PI), 0.0, 1e-12)
            << inclination << " " << raan << " " << u;
        EXPECT_GE(got, 0.0);
        EXPECT_LT(got, 2 * M_PI);
        // The position 10 s later instead of the velocity: the same plane, the same u.
        const Eigen::Vector3d later = OrbitPoint(raan, inclination, u + 0.011, 7.04e6);
        ASSERT_TRUE(ArgumentOfLatitude(r, later, &got));
        EXPECT_NEAR(std::remainder(got - u, 2 * M_PI), 0.0, 1e-12);
        ++cases;
      }
  EXPECT_EQ(cases, 54);
}

TEST(ArgumentOfLatitudeTest, RefusesAnEquatorialOrbitAndParallelVectors) {
  double u = 0.0;
  EXPECT_FALSE(ArgumentOfLatitude(OrbitPoint(0, 0, 1, 7e6),
                                  OrbitPoint(0, 0, 1 + M_PI / 2, 7e3), &u));
  const Eigen::Vector3d r = OrbitPoint(1, 1, 1, 7e6);
  EXPECT_FALSE(ArgumentOfLatitude(r, 2.0 * r, &u));
}

}  // namespace
}  // namespace boresight
