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

// Simpson, even: the integrand is smooth and vanishes at both ends, so 256 panels are
// exact to ~1e-12 (checked against the Rayleigh closed form in the tests). Its angles
// are the same for every radius: their sines, cosines and weights once.
constexpr int kSteps = 256;
struct SimpsonGrid {
  double sin[kSteps + 1], cos[kSteps + 1], weight[kSteps + 1];
};
const SimpsonGrid& Grid() {
  static const SimpsonGrid grid = [] {
    SimpsonGrid g;
    const double h = M_PI / kSteps;
    for (int i = 0; i <= kSteps; ++i) {
      const double t = -0.5 * M_PI + i * h;
      g.sin[i] = std::sin(t);
      g.cos[i] = std::cos(t);
      g.weight[i] = h / 3.0 * (i == 0 || i == kSteps ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0));
    }
    return g;
  }();
  return grid;
}

// P(|x| <= r) and the density of |x| at r, dP/dr = 2 r integral over the half circle
// of the normal density (the derivative is only Newton's direction: the root is
// bracketed, so its accuracy for a very flat ellipse does not matter).
void ProbabilityInside(double s1, double s2, double r, double* p, double* dp) {
  const SimpsonGrid& g = Grid();
  double sum = 0.0, density = 0.0;
  for (int i = 0; i <= kSteps; ++i) {
    const double x = r * g.sin[i], y = r * g.cos[i];
    const double along = std::exp(-0.5 * x * x / (s1 * s1));
    const double across = s2 > 0.0 ? std::erf(y / (s2 * M_SQRT2)) : (y > 0.0 ? 1.0 : 0.0);
    sum += g.weight[i] * along * across * y;
    if (s2 > 0.0) density += g.weight[i] * along * std::exp(-0.5 * y * y / (s2 * s2));
  }
  *p = sum / (s1 * std::sqrt(2.0 * M_PI));
  *dp = s2 > 0.0
            ? 2.0 * r * density / (2.0 * M_PI * s1 * s2)
            : 2.0 * std::exp(-0.5 * r * r / (s1 * s1)) / (s1 * std::sqrt(2.0 * M_PI));
}

}  // namespace

double CircularErrorRadius(double var1, double var2, double p) {
  const double s1 = std::sqrt(std::max(var1, var2)), s2 = std::sqrt(std::min(var1, var2));
  if (!(s1 > 0.0)) return 0.0;
  // Newton inside a bracket that every evaluation narrows (a step outside it bisects),
  // from the circular radius of the mean variance; it stops when a step is below 1e-12
  // relative, a few iterations where bisection to 1e-10 took ~37, and CE90 is computed
  // for every located point of million-observation adjustments.
  double lo = 0.0, hi = 10.0 * s1;
  double r = std::sqrt(0.5 * (s1 * s1 + s2 * s2) * -2.0 * std::log1p(-p));
  if (!(r > lo && r < hi)) r = 0.5 * (lo + hi);
  for (int iteration = 0; iteration < 200; ++iteration) {
    double at = 0.0, slope = 0.0;
    ProbabilityInside(s1, s2, r, &at, &slope);
    (at < p ? lo : hi) = r;
    double next = slope > 0.0 ? r - (at - p) / slope : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const bool done = std::fabs(next - r) <= 1e-12 * r || hi - lo <= 1e-12 * hi;
    r = next;
    if (done) break;
  }
  return r;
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
