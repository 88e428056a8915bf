// The cubic Hermite polynomial on one interval [t0, t0 + h] from the values and first
// derivatives at its ends, with its first two derivatives: the piece both interpolators
// share (positions between two samples; rotation vectors relative to a sample).
#ifndef BORESIGHT_BA_TELEMETRY_CUBIC_HERMITE_H_
#define BORESIGHT_BA_TELEMETRY_CUBIC_HERMITE_H_

#include <Eigen/Core>

namespace boresight {

struct CubicHermiteValue {
  Eigen::Vector3d value = Eigen::Vector3d::Zero();
  Eigen::Vector3d first = Eigen::Vector3d::Zero();   // d/dt, per second
  Eigen::Vector3d second = Eigen::Vector3d::Zero();  // d2/dt2, per second^2
};

// At t0 + tau (tau in [0, h], h > 0 in seconds) the cubic p with p(t0) = p0,
// p'(t0) = m0, p(t0 + h) = p1, p'(t0 + h) = m1. The value is formed as p0 plus terms in
// (p1 - p0), so positions of 1e7 m keep the precision of their difference.
inline CubicHermiteValue EvaluateCubicHermite(const Eigen::Vector3d& p0,
                                              const Eigen::Vector3d& m0,
                                              const Eigen::Vector3d& p1,
                                              const Eigen::Vector3d& m1, double h,
                                              double tau) {
  const double s = tau / h;
  const double s2 = s * s;
  const double s3 = s2 * s;
  // Basis on s in [0, 1]; the one of p0 is 1 - h01, so only the difference enters.
  const double h10 = s3 - 2.0 * s2 + s, h01 = -2.0 * s3 + 3.0 * s2, h11 = s3 - s2;
  const double d10 = 3.0 * s2 - 4.0 * s + 1.0, d01 = -6.0 * s2 + 6.0 * s,
               d11 = 3.0 * s2 - 2.0 * s;
  const double dd10 = 6.0 * s - 4.0, dd01 = -12.0 * s + 6.0, dd11 = 6.0 * s - 2.0;
  const Eigen::Vector3d dp = p1 - p0;
  CubicHermiteValue out;
  out.value = p0 + h01 * dp + h * (h10 * m0 + h11 * m1);
  out.first = d01 / h * dp + d10 * m0 + d11 * m1;
  out.second = dd01 / (h * h) * dp + (dd10 * m0 + dd11 * m1) / h;
  return out;
}

}  // namespace boresight

#endif  // BORESIGHT_BA_TELEMETRY_CUBIC_HERMITE_H_
