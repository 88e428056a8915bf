// The horizontal error ellipse of a sample of 2-D errors (east, north, m): the sample
// mean and covariance (n - 1), and the covariance's principal axes as a 1-sigma ellipse
// (semi-axes sqrt of its eigenvalues) and a 95 % one (scaled by sqrt(chi2_2(0.95)) =
// sqrt(-2 ln 0.05), the radius holding 95 % of a 2-D Gaussian).
#ifndef BORESIGHT_BA_STATS_ERROR_ELLIPSE_H_
#define BORESIGHT_BA_STATS_ERROR_ELLIPSE_H_

#include <Eigen/Core>
#include <cmath>
#include <vector>

namespace boresight {

// sqrt(chi2_2 quantile at 0.95) = sqrt(-2 ln 0.05).
inline const double kEllipse95Scale = std::sqrt(-2.0 * std::log(0.05));

struct ErrorEllipse {
  int n = 0;
  Eigen::Vector2d mean_m = Eigen::Vector2d::Constant(NAN);
  Eigen::Matrix2d covariance_m2 = Eigen::Matrix2d::Constant(NAN);
  double semi_major_m = NAN;  // 1 sigma
  double semi_minor_m = NAN;
  double angle_rad = NAN;  // of the major axis, from east towards north, in (-pi/2, pi/2]
};

// The principal axes of a 2-D covariance (east, north, m^2), n and mean left unset.
ErrorEllipse EllipseOfCovariance(const Eigen::Matrix2d& covariance_m2);

// From the finite errors of `errors_m` (NaN entries skipped); NaN fields below n = 2.
ErrorEllipse ErrorEllipseOf(const std::vector<Eigen::Vector2d>& errors_m);

}  // namespace boresight

#endif  // BORESIGHT_BA_STATS_ERROR_ELLIPSE_H_
