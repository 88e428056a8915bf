// Brown-Conrady forward map, its Jacobians, the Newton inverse and the fold check.
// The forward map is written as x + displacement with every displacement term a product
// that has a coefficient as a factor: zero coefficients give +-0 terms, so x + (+-0) == x
// and 1 + (+-0) == 1 exactly, and a camera without distortion keeps its pinhole numbers
// to the last bit.
#include "ba/geometry/lens_distortion.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace boresight {
namespace {

std::string Number(double v, const char* format = "%.10g") {
  char buf[48];
  std::snprintf(buf, sizeof(buf), format, v);
  return buf;
}

std::string Point(const Eigen::Vector2d& p) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "(%.10g, %.10g)", p.x(), p.y());
  return buf;
}

double Determinant(const Eigen::Matrix2d& j) {
  return j(0, 0) * j(1, 1) - j(0, 1) * j(1, 0);
}

// The conditions of IsInvertibleOver at r u (r > 0, u a unit direction).
bool MonotoneAt(const BrownConrady& d, const Eigen::Vector2d& u, double r) {
  Eigen::Matrix2d j;
  const Eigen::Vector2d xd = d.Distort(r * u, &j);
  // d|xd|/dr = xd . (J u) / |xd|; written so that NaN fails.
  return Determinant(j) > 0.0 && xd.dot(j * u) > 0.0;
}

}  // namespace

BrownConrady BrownConrady::FromArray(const double* c) {
  BrownConrady d;
  d.k1 = c[0];
  d.k2 = c[1];
  d.k3 = c[2];
  d.p1 = c[3];
  d.p2 = c[4];
  return d;
}

std::string BrownConrady::Describe() const {
  char buf[160];
  std::snprintf(buf, sizeof(buf), "k1=%.10g, k2=%.10g, k3=%.10g, p1=%.10g, p2=%.10g", k1,
                k2, k3, p1, p2);
  return buf;
}

Eigen::Vector2d BrownConrady::Displacement(const Eigen::Vector2d& p) const {
  const double x = p.x(), y = p.y();
  const double r2 = x * x + y * y;
  // (1 + k1 r2 + k2 r2^2 + k3 r2^3) - 1 by Horner.
  const double radial = r2 * (k1 + r2 * (k2 + r2 * k3));
  const double xy2 = 2.0 * x * y;
  return {x * radial + (p1 * xy2 + p2 * (r2 + 2.0 * x * x)),
          y * radial + (p1 * (r2 + 2.0 * y * y) + p2 * xy2)};
}

Eigen::Vector2d BrownConrady::Distort(const Eigen::Vector2d& p, Eigen::Matrix2d* J_xd_x,
                                      Matrix25* J_xd_c) const {
  const double x = p.x(), y = p.y();
  const double r2 = x * x + y * y;
  if (J_xd_x != nullptr) {
    const double radial = r2 * (k1 + r2 * (k2 + r2 * k3));  // as in Displacement
    const double d_radial_d_r2 = k1 + r2 * (2.0 * k2 + 3.0 * k3 * r2);
    // d xd/dy = d yd/dx: both are 2 x y R' + 2 p1 x + 2 p2 y.
    const double off = 2.0 * x * y * d_radial_d_r2 + 2.0 * (p1 * x + p2 * y);
    (*J_xd_x)(0, 0) =
        1.0 + (radial + 2.0 * x * x * d_radial_d_r2 + (2.0 * p1 * y + 6.0 * p2 * x));
    (*J_xd_x)(0, 1) = off;
    (*J_xd_x)(1, 0) = off;
    (*J_xd_x)(1, 1) =
        1.0 + (radial + 2.0 * y * y * d_radial_d_r2 + (6.0 * p1 * y + 2.0 * p2 * x));
  }
  if (J_xd_c != nullptr) {
    const double r4 = r2 * r2;
    const double xy2 = 2.0 * x * y;
    *J_xd_c << x * r2, x * r4, x * r4 * r2, xy2, r2 + 2.0 * x * x,  //
        y * r2, y * r4, y * r4 * r2, r2 + 2.0 * y * y, xy2;
  }
  return p + Displacement(p);
}

bool Undistort(const BrownConrady& distortion, const Eigen::Vector2d& xd,
               Eigen::Vector2d* x, std::string* error, const UndistortOptions& options) {
  const double tolerance = options.tolerance * (1.0 + xd.cwiseAbs().maxCoeff());
  Eigen::Vector2d p = xd;
  double misfit = INFINITY;
  for (int it = 0; it <= options.max_iterations; ++it) {
    Eigen::Matrix2d j;
    const Eigen::Vector2d f = distortion.Distort(p, &j) - xd;
    misfit = f.cwiseAbs().maxCoeff();
    if (!(std::isfinite(misfit) && j.allFinite())) break;
    const double det = Determinant(j);
    // Refused even at a converged iterate: beyond a fold a second x maps to the same xd.
    if (!(det > 0.0)) {
      *error = "undistort: distortion " + distortion.Describe() +
               " folds at x = " + Point(p) + " (det J_xd_x = " + Number(det, "%.3g") +
               ") on the way to xd = " + Point(xd) + ": no unique inverse there";
      return false;
    }
    if (misfit <= tolerance) {
      *x = p;
      return true;
    }
    if (it == options.max_iterations) break;
    // The 2x2 inverse written out: J^-1 = [j11 -j01; -j10 j00] / det.
    p.x() -= (j(1, 1) * f.x() - j(0, 1) * f.y()) / det;
    p.y() -= (j(0, 0) * f.y() - j(1, 0) * f.x()) / det;
  }
  *error = "undistort: distortion " + distortion.Describe() +
           " did not converge for xd = " + Point(xd) + " in " +
           std::to_string(options.max_iterations) + " Newton iterations (misfit " +
           Number(misfit, "%.3g") + ", tolerance " + Number(tolerance, "%.3g") + ")";
  return false;
}

bool IsInvertibleOver(const BrownConrady& distortion, double max_radius,
                      std::string* why) {
  if (!(max_radius > 0.0 && std::isfinite(max_radius))) {
    *why = "distortion check: the frame's normalised corner radius must be > 0, found " +
           Number(max_radius);
    return false;
  }
  constexpr int kDirections = 360;  // every 1 deg
  constexpr int kSteps = 1024;      // along each ray, out to max_radius
  const double step = max_radius / kSteps;
  double fold_radius = INFINITY, fold_direction_deg = 0.0;
  for (int a = 0; a < kDirections; ++a) {
    const double phi = 2.0 * M_PI * a / kDirections;
    const Eigen::Vector2d u(std::cos(phi), std::sin(phi));
    for (int i = 1; i <= kSteps; ++i) {
      const double r = i == kSteps ? max_radius : i * step;
      if (r >= fold_radius) break;  // a fold nearer the centre is known already
      if (MonotoneAt(distortion, u, r)) continue;
      // Bisect between the last good radius and this one (r = 0 is always good: J = I).
      double good = (i - 1) * step, bad = r;
      while (bad - good > 1e-12 * max_radius) {
        const double mid = 0.5 * (good + bad);
        (MonotoneAt(distortion, u, mid) ? good : bad) = mid;
      }
      fold_radius = bad;
      fold_direction_deg = 360.0 * a / kDirections;
      break;
    }
  }
  if (std::isinf(fold_radius)) return true;
  *why = "distortion " + distortion.Describe() + " folds at normalised radius " +
         Number(fold_radius) + " (direction " + Number(fold_direction_deg, "%.1f") +
         " deg from +x)" + ", inside the frame's corner radius " + Number(max_radius) +
         ": det J_xd_x or d|xd|/dr reaches 0 there, so pixels beyond it have no unique "
         "direction";
  return false;
}

}  // namespace boresight
