// Position interpolation: the simulator's 670 km circular orbit sampled at 1 Hz over
// 1e4 s, by Lagrange and by Hermite, against the analytic state; the Lagrange window;
// the analytic derivatives against central differences; exact reproduction of
// polynomials on uneven spacing; short streams and bad input.
#include "ba/telemetry/position_interpolation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "ba/sim/orbit.h"

namespace boresight {
namespace {

// A measured error for the XML report (--gtest_output=xml), in %g form.
std::string Sci(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

constexpr double kAltitudeM = 670e3;
constexpr double kSpanS = 1e4;  // 10001 samples at 1 Hz, 1.7 orbits

CircularOrbit TestOrbit() {
  CircularOrbit orbit;
  orbit.radius_m = 6378137.0 + kAltitudeM;
  orbit.inclination_rad = 97.9 * M_PI / 180.0;
  orbit.raan_rad = 0.7;
  orbit.arg_latitude0_rad = 0.3;
  orbit.mean_motion_rad_s = std::sqrt(kEarthGm / std::pow(orbit.radius_m, 3));
  return orbit;
}

PositionState Truth(const CircularOrbit& orbit, double t_s) {
  PositionState s;
  orbit.InertialState(t_s, &s.position_m, &s.velocity_mps);
  const double n = orbit.mean_motion_rad_s;
  s.acceleration_mps2 = -n * n * s.position_m;  // circular: exactly centripetal
  return s;
}

// The orbit sampled at 1 Hz on [0, kSpanS]; velocities only if asked.
PositionInterpolator SampledOrbit(const CircularOrbit& orbit, bool with_velocity) {
  std::vector<double> t;
  std::vector<Eigen::Vector3d> r, v;
  for (int k = 0; k <= static_cast<int>(kSpanS); ++k) {
    const PositionState s = Truth(orbit, k);
    t.push_back(k);
    r.push_back(s.position_m);
    if (with_velocity) v.push_back(s.velocity_mps);
  }
  PositionInterpolator interpolator;
  std::string error;
  EXPECT_TRUE(PositionInterpolator::Create(t, r, v, &interpolator, &error)) << error;
  return interpolator;
}

struct MaxErrors {
  double position_m = 0.0, velocity_mps = 0.0, acceleration_mps2 = 0.0;
};

// 10 points per interval, both ends included, over the whole stream.
MaxErrors DenseErrors(const PositionInterpolator& interpolator,
                      const CircularOrbit& orbit) {
  MaxErrors e;
  for (int k = 0; k < static_cast<int>(kSpanS); ++k) {
    for (int i = 0; i <= 10; ++i) {
      const double t = k + 0.1 * i;
      const PositionState got = interpolator.At(t);
      const PositionState truth = Truth(orbit, t);
      e.position_m = std::max(e.position_m, (got.position_m - truth.position_m).norm());
      e.velocity_mps =
          std::max(e.velocity_mps, (got.velocity_mps - truth.velocity_mps).norm());
      e.acceleration_mps2 = std::max(
          e.acceleration_mps2, (got.acceleration_mps2 - truth.acceleration_mps2).norm());
    }
  }
  return e;
}

// The truth itself is rounded: cos/sin of u ~ 10 rad carry ulp(u) = 2e-15 rad, 1.4e-8 m
// at R = 7e6 m, in every sample. Interpolation multiplies that by the Lebesgue constant
// of the basis and its derivatives (8 points, the window shifted at the ends: < 20 for
// values, < 100 per second for slopes, < 1000 per s^2 for curvature, generously).
constexpr double kTruthNoiseM = 1.4e-8;

TEST(PositionInterpolationTest, LagrangeOnTheOrbitAt1HzIsWithinRounding) {
  const CircularOrbit orbit = TestOrbit();
  const MaxErrors e = DenseErrors(SampledOrbit(orbit, false), orbit);
  RecordProperty("max_position_error_m", Sci(e.position_m));
  RecordProperty("max_velocity_error_mps", Sci(e.velocity_mps));
  RecordProperty("max_acceleration_error_mps2", Sci(e.acceleration_mps2));
  // Truncation: R n^8 / 8! max|prod(t - t_j)| < 7e6 (1.07e-3)^8 / 40320 * 700 = 2e-19 m
  // (and n times that per derivative), so only the rounding floor remains. Requirement:
  // 1 mm; asserted: the floor.
  EXPECT_LT(e.position_m, 20 * kTruthNoiseM);
  EXPECT_LT(e.velocity_mps, 100 * kTruthNoiseM);
  EXPECT_LT(e.acceleration_mps2, 1000 * kTruthNoiseM);
}

TEST(PositionInterpolationTest, HermiteOnTheOrbitAt1HzMeetsItsTruncationBounds) {
  const CircularOrbit orbit = TestOrbit();
  const MaxErrors e = DenseErrors(SampledOrbit(orbit, true), orbit);
  RecordProperty("max_position_error_m", Sci(e.position_m));
  RecordProperty("max_velocity_error_mps", Sci(e.velocity_mps));
  RecordProperty("max_acceleration_error_mps2", Sci(e.acceleration_mps2));
  // Cubic Hermite on an interval h = 1 s: |e| <= h^4/384 f4, |e'| <= sqrt(3)/216 h^3 f4,
  // |e''| <= h^2/12 f4, with f4 = |r''''| = R n^4 = 9.2e-6 m/s^4: 2.4e-8 m, 7.4e-8 m/s,
  // 7.7e-7 m/s^2. Allowed: twice that plus the rounding floor (two samples enter).
  const double n = orbit.mean_motion_rad_s;
  const double f4 = orbit.radius_m * std::pow(n, 4);
  EXPECT_LT(e.position_m, 2 * f4 / 384 + 4 * kTruthNoiseM);
  EXPECT_LT(e.velocity_mps, 2 * std::sqrt(3.0) / 216 * f4 + 10 * kTruthNoiseM);
  EXPECT_LT(e.acceleration_mps2, 2 * f4 / 12 + 20 * kTruthNoiseM);
  // And the two truncation terms are really there (a Hermite that ignored velocities, or
  // Lagrange by mistake, would be far better or far worse).
  EXPECT_GT(e.acceleration_mps2, 0.2 * f4 / 12);
}

// Central differences of At() inside intervals (t +- h in the same interval, so the
// Hermite cubic and the Lagrange window do not change). h = 0.01 s. Velocity: truncation
// h^2/6 |r'''| = 1.4e-7 m/s (R n^3 = 8.6e-3 m/s^3), rounding ulp(7e6 m) / (2h) = 5e-8
// m/s. Acceleration: truncation h^2/6 |r''''| = 2e-10 m/s^2; rounding of the velocities,
// eps * 3e4 m (the window's extent) * sum |L_i'| (< 10 /s) = 3e-11 m/s, over 2h: 3e-9.
TEST(PositionInterpolationTest, DerivativesMatchCentralDifferences) {
  const CircularOrbit orbit = TestOrbit();
  for (bool with_velocity : {false, true}) {
    const PositionInterpolator interpolator = SampledOrbit(orbit, with_velocity);
    const double h = 0.01;
    for (double t : {0.3, 1.5, 3.7, 2500.25, 5000.5, 9996.4, 9999.8}) {
      const PositionState s = interpolator.At(t);
      const PositionState plus = interpolator.At(t + h), minus = interpolator.At(t - h);
      const Eigen::Vector3d velocity = (plus.position_m - minus.position_m) / (2 * h);
      const Eigen::Vector3d acceleration =
          (plus.velocity_mps - minus.velocity_mps) / (2 * h);
      EXPECT_LT((velocity - s.velocity_mps).norm(), 5e-7)
          << "t " << t << " hermite " << with_velocity;
      EXPECT_LT((acceleration - s.acceleration_mps2).norm(), 1e-8)
          << "t " << t << " hermite " << with_velocity;
    }
  }
}

// p(t) = sum_i c_i (t - 3)^i per axis, of the given degree, and its two derivatives.
PositionState Polynomial(int degree, double t) {
  PositionState s;
  const Eigen::Vector3d c0(7e6, -2e6, 1e6);
  for (int i = 0; i <= degree; ++i) {
    const Eigen::Vector3d ci = (i == 0) ? c0 : Eigen::Vector3d(1.0, -0.5, 0.25) / (i + 1);
    const double x = t - 3.0;
    s.position_m += ci * std::pow(x, i);
    if (i >= 1) s.velocity_mps += ci * i * std::pow(x, i - 1);
    if (i >= 2) s.acceleration_mps2 += ci * i * (i - 1) * std::pow(x, i - 2);
  }
  return s;
}

TEST(PositionInterpolationTest, LagrangeReproducesPolynomialsOnUnevenSpacing) {
  // 12 uneven times (steps 0.4 to 1.3 s): the 8-point windows (shifted at both ends)
  // reproduce degree 7; 4 samples (all used) reproduce degree 3. Exact but for the
  // rounding of the 7e6 m samples (half an ulp, 4.7e-10 m) times the windows' Lebesgue
  // constant, 9.2 for these nodes: 5e-9 m. (Clustered nodes, 0.1 s apart among 1 s steps,
  // raise the constant above 100.)
  const std::vector<double> all = {0.0, 0.7, 1.1, 2.0, 2.6, 3.9,
                                   4.4, 5.0, 6.1, 6.6, 7.5, 8.3};
  for (int count : {12, 4}) {
    const int degree = std::min(count, PositionInterpolator::kLagrangePoints) - 1;
    const std::vector<double> t(all.begin(), all.begin() + count);
    std::vector<Eigen::Vector3d> r;
    for (double ti : t) r.push_back(Polynomial(degree, ti).position_m);
    PositionInterpolator interpolator;
    std::string error;
    ASSERT_TRUE(PositionInterpolator::Create(t, r, {}, &interpolator, &error)) << error;
    for (double x = t.front(); x <= t.back(); x += 0.05) {
      const PositionState got = interpolator.At(x), want = Polynomial(degree, x);
      EXPECT_LT((got.position_m - want.position_m).norm(), 1e-8) << "t " << x;
      EXPECT_LT((got.velocity_mps - want.velocity_mps).norm(), 1e-7) << "t " << x;
      EXPECT_LT((got.acceleration_mps2 - want.acceleration_mps2).norm(), 1e-6)
          << "t " << x;
    }
  }
}

TEST(PositionInterpolationTest, LagrangeUsesTheFourSamplesOnEachSideOfTheInterval) {
  // A unit spike at sample j: inside interval k the interpolant is the basis function of
  // j, non-zero exactly when j is in the window (k-3 .. k+4, shifted inwards at the
  // ends).
  constexpr int kSamples = 20;
  std::vector<double> t;
  for (int i = 0; i < kSamples; ++i) t.push_back(100.0 + i);
  for (int j = 0; j < kSamples; ++j) {
    std::vector<Eigen::Vector3d> r(kSamples, Eigen::Vector3d::Zero());
    r[j].x() = 1.0;
    PositionInterpolator interpolator;
    std::string error;
    ASSERT_TRUE(PositionInterpolator::Create(t, r, {}, &interpolator, &error)) << error;
    for (int k = 0; k + 1 < kSamples; ++k) {
      const int first = std::clamp(k - 3, 0, kSamples - 8);
      const bool in_window = j >= first && j < first + 8;
      const double value = interpolator.At(t[k] + 0.5).position_m.x();
      // Mid-interval, a basis function of 8 equispaced nodes is at least 2.4e-3 in size
      // (an end node seen from the centre interval: 12.3 / 7!); outside, nothing enters.
      if (in_window) {
        EXPECT_GT(std::abs(value), 2e-3) << "spike " << j << " interval " << k;
      } else {
        EXPECT_EQ(value, 0.0) << "spike " << j << " interval " << k;
      }
    }
  }
}

TEST(PositionInterpolationTest, TwoSamplesAreALineOrAHermiteCubic) {
  const std::vector<double> t = {10.0, 12.0};
  const PositionState a = Polynomial(3, t[0]), b = Polynomial(3, t[1]);
  PositionInterpolator line, cubic;
  std::string error;
  ASSERT_TRUE(
      PositionInterpolator::Create(t, {a.position_m, b.position_m}, {}, &line, &error));
  ASSERT_TRUE(PositionInterpolator::Create(
      t, {a.position_m, b.position_m}, {a.velocity_mps, b.velocity_mps}, &cubic, &error));
  const PositionState mid = line.At(11.0);
  EXPECT_LT((mid.position_m - 0.5 * (a.position_m + b.position_m)).norm(), 1e-8);
  EXPECT_LT((mid.velocity_mps - (b.position_m - a.position_m) / 2.0).norm(), 1e-8);
  EXPECT_LT(mid.acceleration_mps2.norm(), 1e-12);
  // A cubic is reproduced exactly by Hermite, ends included.
  for (double x : {10.0, 10.3, 11.0, 11.9, 12.0}) {
    const PositionState got = cubic.At(x), want = Polynomial(3, x);
    EXPECT_LT((got.position_m - want.position_m).norm(), 1e-8) << "t " << x;
    EXPECT_LT((got.velocity_mps - want.velocity_mps).norm(), 1e-8) << "t " << x;
    EXPECT_LT((got.acceleration_mps2 - want.acceleration_mps2).norm(), 1e-8) << "t " << x;
  }
}

TEST(PositionInterpolationTest, SamplesAreReproducedAtTheEndsAndInside) {
  const CircularOrbit orbit = TestOrbit();
  for (bool with_velocity : {false, true}) {
    const PositionInterpolator interpolator = SampledOrbit(orbit, with_velocity);
    for (double t : {0.0, 1.0, 4.0, 5000.0, kSpanS - 1, kSpanS}) {
      // Only the rounding of the reference position added back: ulp(7e6 m) = 1e-9 m.
      EXPECT_LT((interpolator.At(t).position_m - Truth(orbit, t).position_m).norm(), 4e-9)
          << "t " << t << " hermite " << with_velocity;
    }
  }
}

TEST(PositionInterpolationTest, CreateRefusesBadInput) {
  const Eigen::Vector3d p(7e6, 0, 0);
  PositionInterpolator out;
  std::string error;
  EXPECT_FALSE(PositionInterpolator::Create({0.0}, {p}, {}, &out, &error));
  EXPECT_NE(error.find("at least 2"), std::string::npos) << error;
  EXPECT_FALSE(PositionInterpolator::Create({}, {}, {}, &out, &error));
  EXPECT_FALSE(PositionInterpolator::Create({0.0, 1.0}, {p}, {}, &out, &error));
  EXPECT_NE(error.find("one position per sample"), std::string::npos) << error;
  EXPECT_FALSE(PositionInterpolator::Create({0.0, 1.0}, {p, p}, {p}, &out, &error));
  EXPECT_NE(error.find("velocities"), std::string::npos) << error;
  EXPECT_FALSE(
      PositionInterpolator::Create({0.0, 2.0, 1.0}, {p, p, p}, {}, &out, &error));
  EXPECT_NE(error.find("strictly increasing"), std::string::npos) << error;
  EXPECT_FALSE(
      PositionInterpolator::Create({0.0, 1.0, 1.0}, {p, p, p}, {}, &out, &error));
  EXPECT_NE(error.find("strictly increasing"), std::string::npos) << error;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(PositionInterpolator::Create({0.0, nan}, {p, p}, {}, &out, &error));
  EXPECT_FALSE(PositionInterpolator::Create({0.0, 1.0}, {p, Eigen::Vector3d(nan, 0, 0)},
                                            {}, &out, &error));
  EXPECT_NE(error.find("finite positions"), std::string::npos) << error;
  EXPECT_TRUE(PositionInterpolator::Create({0.0, 1.0}, {p, p}, {}, &out, &error));
}

}  // namespace
}  // namespace boresight
