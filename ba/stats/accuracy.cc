// P(|x| <= r) by integrating over the major axis: with x1 = r sin t,
// P = integral_{-pi/2}^{pi/2} phi(r sin t / s1) / s1 * erf(r cos t / (s2 sqrt 2)) r cos t dt
// (s1 >= s2); smooth for any s2, including the degenerate s2 = 0 (then erf = 1).
#include "ba/stats/accuracy.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "ba/geometry/wgs84.h"

namespace boresight {
namespace {

double ProbabilityInside(double s1, double s2, double r) {
  // Simpson, even: the integrand is smooth and vanishes at both ends, so 256 panels are
  // exact to ~1e-12 (checked against the Rayleigh closed form in the tests).
  constexpr int kSteps = 256;
  const double h = M_PI / kSteps;
  double sum = 0.0;
  for (int i = 0; i <= kSteps; ++i) {
    const double t = -0.5 * M_PI + i * h;
    const double x = r * std::sin(t), y = r * std::cos(t);
    const double across = s2 > 0.0 ? std::erf(y / (s2 * M_SQRT2)) : (y > 0.0 ? 1.0 : 0.0);
    const double f = std::exp(-0.5 * x * x / (s1 * s1)) / (s1 * std::sqrt(2.0 * M_PI)) *
                     across * y;
    sum += f * (i == 0 || i == kSteps ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0));
  }
  return sum * h / 3.0;
}

}  // namespace

double CircularErrorRadius(double var1, double var2, double p) {
  const double s1 = std::sqrt(std::max(var1, var2)), s2 = std::sqrt(std::min(var1, var2));
  if (!(s1 > 0.0)) return 0.0;
  double lo = 0.0, hi = 10.0 * s1;
  // 1e-10 relative is ~37 halvings: far below any accuracy figure's meaning, and CE90 is
  // computed for every located point of million-observation adjustments.
  while (hi - lo > 1e-10 * hi) {
    const double mid = 0.5 * (lo + hi);
    (ProbabilityInside(s1, s2, mid) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

PointAccuracy AccuracyFromEcefCovariance(const Eigen::Matrix3d& cov_ecef_m2, double lat_rad,
                                         double lon_rad) {
  const Eigen::Matrix3d r = EcefFromEnu(lat_rad, lon_rad);
  const Eigen::Matrix3d cov_enu = r.transpose() * cov_ecef_m2 * r;
  PointAccuracy a;
  a.sd_enu_m = cov_enu.diagonal().cwiseMax(0.0).cwiseSqrt();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov_enu.topLeftCorner<2, 2>());
  a.ce90_m = CircularErrorRadius(std::max(eig.eigenvalues()[0], 0.0),
                                 std::max(eig.eigenvalues()[1], 0.0), 0.9);
  a.le90_m = 1.6448536269514722 * a.sd_enu_m.z();
  return a;
}

}  // namespace boresight
