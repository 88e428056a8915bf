// CE90 / LE90 against closed forms: a circular normal has CE_p = sigma sqrt(-2 ln(1-p))
// (Rayleigh); a 1-D normal has CE90 = 1.6449 sigma; 2.1460 sigma_c for equal sigmas.
#include "ba/stats/accuracy.h"

#include <gtest/gtest.h>

#include <cmath>

namespace boresight {
namespace {

TEST(AccuracyTest, CircularAndDegenerateCases) {
  EXPECT_NEAR(CircularErrorRadius(4.0, 4.0, 0.9), 2.0 * std::sqrt(-2.0 * std::log(0.1)), 1e-9);
  EXPECT_NEAR(CircularErrorRadius(4.0, 4.0, 0.5), 2.0 * std::sqrt(-2.0 * std::log(0.5)), 1e-9);
  EXPECT_NEAR(CircularErrorRadius(9.0, 0.0, 0.9), 3.0 * 1.6448536269514722, 1e-5);
  EXPECT_EQ(CircularErrorRadius(0.0, 0.0, 0.9), 0.0);
}

TEST(AccuracyTest, EnuFromEcefCovariance) {
  // An ECEF covariance built as R diag(1, 4, 9) R^T must give sd (1, 2, 3) in ENU.
  const double lat = 0.87, lon = 0.52;
  Eigen::Matrix3d r;
  const double sl = std::sin(lat), cl = std::cos(lat), so = std::sin(lon), co = std::cos(lon);
  r.col(0) << -so, co, 0;
  r.col(1) << -sl * co, -sl * so, cl;
  r.col(2) << cl * co, cl * so, sl;
  const Eigen::Matrix3d cov = r * Eigen::Vector3d(1, 4, 9).asDiagonal() * r.transpose();
  const PointAccuracy a = AccuracyFromEcefCovariance(cov, lat, lon);
  EXPECT_NEAR(a.sd_enu_m.x(), 1.0, 1e-12);
  EXPECT_NEAR(a.sd_enu_m.y(), 2.0, 1e-12);
  EXPECT_NEAR(a.sd_enu_m.z(), 3.0, 1e-12);
  EXPECT_NEAR(a.le90_m, 3.0 * 1.6448536269514722, 1e-12);
  EXPECT_GT(a.ce90_m, 2.0 * 1.6448536269514722);  // at least the major axis' quantile
  EXPECT_LT(a.ce90_m, 2.0 * 2.1460 * 1.5);
}

}  // namespace
}  // namespace boresight
