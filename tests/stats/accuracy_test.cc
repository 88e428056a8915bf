// CE90 / LE90 against closed forms: a circular normal has CE_p = sigma sqrt(-2 ln(1-p))
// (Rayleigh); a 1-D normal has CE90 = 1.6449 sigma; 2.1460 sigma_c for equal sigmas. An
// elliptical normal against an independent reference: polar coordinates, the radial
// integral in closed form, the angle by the trapezoid rule (not the implementation's
// integral over the major axis with erf and Simpson).
#include "ba/stats/accuracy.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace boresight {
namespace {

// P(|x| <= r), x ~ N(0, diag(s1^2, s2^2)), s1, s2 > 0. In polar coordinates the density
// is exp(-rho^2 a(t) / 2) / (2 pi s1 s2) with a(t) = cos^2 t / s1^2 + sin^2 t / s2^2, so
//   P = 1 / (2 pi s1 s2) * integral_0^{2 pi} (1 - exp(-r^2 a(t) / 2)) / a(t) dt.
// The integrand is smooth and 2 pi-periodic, where the trapezoid rule converges
// geometrically: n = 512 and 1024 agree to the rounding of the sum, 2e-14 (asserted
// below), i.e. ~1e-13 in a radius.
double ReferenceProbabilityInside(double s1, double s2, double r, int n) {
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double t = 2.0 * M_PI * k / n;
    const double c = std::cos(t), s = std::sin(t);
    const double a = c * c / (s1 * s1) + s * s / (s2 * s2);
    sum += -std::expm1(-0.5 * r * r * a) / a;
  }
  return sum / (n * s1 * s2);  // (2 pi / n) * sum / (2 pi s1 s2)
}

// The radius holding probability p: bisection to the last bit (P is increasing in r).
double ReferenceRadius(double s1, double s2, double p) {
  double lo = 0.0, hi = 20.0 * std::max(s1, s2);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) break;
    (ReferenceProbabilityInside(s1, s2, mid, 1024) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// The implementation bisects to a bracket of 1e-10 relative width and returns its middle,
// so it is within 0.5e-10 r of the root of its own P; its 256-panel Simpson rule is good
// to ~1e-12 in P, i.e. ~1e-11 in r (dP/dr = 0.11 /m at the (1, 2) m CE90). 1e-10 r
// covers both; measured: 9.1e-11 m at (1, 2) m, at most 2.8e-11 r over the cases below.
constexpr double kImplementationRelTol = 1e-10;

TEST(AccuracyTest, CircularAndDegenerateCases) {
  EXPECT_NEAR(CircularErrorRadius(4.0, 4.0, 0.9), 2.0 * std::sqrt(-2.0 * std::log(0.1)),
              1e-9);
  EXPECT_NEAR(CircularErrorRadius(4.0, 4.0, 0.5), 2.0 * std::sqrt(-2.0 * std::log(0.5)),
              1e-9);
  EXPECT_NEAR(CircularErrorRadius(9.0, 0.0, 0.9), 3.0 * 1.6448536269514722, 1e-5);
  EXPECT_EQ(CircularErrorRadius(0.0, 0.0, 0.9), 0.0);
}

TEST(AccuracyTest, EnuFromEcefCovariance) {
  // An ECEF covariance built as R diag(1, 4, 9) R^T must give sd (1, 2, 3) in ENU.
  const double lat = 0.87, lon = 0.52;
  Eigen::Matrix3d r;
  const double sl = std::sin(lat), cl = std::cos(lat), so = std::sin(lon),
               co = std::cos(lon);
  r.col(0) << -so, co, 0;
  r.col(1) << -sl * co, -sl * so, cl;
  r.col(2) << cl * co, cl * so, sl;
  const Eigen::Matrix3d cov = r * Eigen::Vector3d(1, 4, 9).asDiagonal() * r.transpose();
  const PointAccuracy a = AccuracyFromEcefCovariance(cov, lat, lon);
  EXPECT_NEAR(a.sd_enu_m.x(), 1.0, 1e-12);
  EXPECT_NEAR(a.sd_enu_m.y(), 2.0, 1e-12);
  EXPECT_NEAR(a.sd_enu_m.z(), 3.0, 1e-12);
  EXPECT_NEAR(a.le90_m, 3.0 * 1.6448536269514722, 1e-12);
  // Horizontal sds (1, 2) m: the exact CE90 (3.4742 m, see the test below); the ENU
  // rotation and the 2x2 eigenvalues add ~1e-15 to the implementation's own error.
  const double ce90 = ReferenceRadius(1.0, 2.0, 0.9);
  EXPECT_NEAR(a.ce90_m, ce90, kImplementationRelTol * ce90);
}

TEST(AccuracyTest, ReferenceIsConvergedAndExactForACircle) {
  for (double r : {0.5, 2.0, 3.5, 6.0}) {
    EXPECT_NEAR(ReferenceProbabilityInside(1.0, 2.0, r, 512),
                ReferenceProbabilityInside(1.0, 2.0, r, 1024), 2e-14)
        << r;
    EXPECT_NEAR(ReferenceProbabilityInside(1.5, 1.5, r, 1024),
                -std::expm1(-r * r / (2.0 * 1.5 * 1.5)), 2e-14)
        << r;
  }
}

TEST(AccuracyTest, EllipticalMatchesTheIndependentReference) {
  // sigmas (1, 2): CE90 = 3.4741598685 (the 2.146 sigma_c rule with sigma_c = 1.5 gives
  // 3.22, the major axis' 1-D quantile 3.29). The literal was reproduced to 1e-14 by a
  // third route, the radial (Hoyt) density rho / (s1 s2) exp(-rho^2 (s1^2 + s2^2) /
  // (4 s1^2 s2^2)) I0(rho^2 (s2^2 - s1^2) / (4 s1^2 s2^2)) integrated by Simpson; it
  // guards the reference against a slip. Both variance orders: the implementation sorts.
  const double ce90 = ReferenceRadius(1.0, 2.0, 0.9);
  EXPECT_NEAR(ce90, 3.4741598685, 1e-10);
  EXPECT_NEAR(CircularErrorRadius(1.0, 4.0, 0.9), ce90, kImplementationRelTol * ce90);
  EXPECT_NEAR(CircularErrorRadius(4.0, 1.0, 0.9), ce90, kImplementationRelTol * ce90);
  // Other shapes and levels: near-degenerate (1:10), the median, a 99 % radius.
  struct Case {
    double s1, s2, p;
  };
  for (const Case& c :
       {Case{1.0, 10.0, 0.9}, Case{3.0, 0.5, 0.5}, Case{2.0, 1.2, 0.99}}) {
    const double expected = ReferenceRadius(c.s1, c.s2, c.p);
    EXPECT_NEAR(CircularErrorRadius(c.s1 * c.s1, c.s2 * c.s2, c.p), expected,
                kImplementationRelTol * expected)
        << c.s1 << " " << c.s2 << " " << c.p;
  }
}

}  // namespace
}  // namespace boresight
