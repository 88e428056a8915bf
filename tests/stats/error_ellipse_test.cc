// Error ellipses (ba/stats/error_ellipse.h): the axes and angle of a sample built on
// known axes, the 95 % scale, and the degenerate cases.
#include "ba/stats/error_ellipse.h"

#include <gtest/gtest.h>

#include "ba/stats/chi_square.h"

namespace boresight {
namespace {

TEST(ErrorEllipseTest, AxesAndAngleOfASampleOnKnownAxes) {
  // +-v1, +-v2 about a mean: sample covariance (2 v1 v1^T + 2 v2 v2^T) / 3.
  const double a = 3.0, b = 1.0, phi = 30.0 * M_PI / 180.0;
  const Eigen::Vector2d v1(a * std::cos(phi), a * std::sin(phi));
  const Eigen::Vector2d v2(-b * std::sin(phi), b * std::cos(phi));
  const Eigen::Vector2d mean(5.0, -2.0);
  const ErrorEllipse e = ErrorEllipseOf(
      {mean + v1, mean - v1, mean + v2, mean - v2, Eigen::Vector2d(NAN, 0.0)});
  EXPECT_EQ(e.n, 4);
  EXPECT_NEAR((e.mean_m - mean).norm(), 0.0, 1e-12);
  EXPECT_NEAR(e.semi_major_m, a * std::sqrt(2.0 / 3.0), 1e-12);
  EXPECT_NEAR(e.semi_minor_m, b * std::sqrt(2.0 / 3.0), 1e-12);
  EXPECT_NEAR(e.angle_rad, phi, 1e-12);
  // A major axis pointing into the other half-plane is the same axis.
  const ErrorEllipse f = ErrorEllipseOf({-v1, v1, v2, -v2});
  EXPECT_NEAR(f.angle_rad, phi, 1e-12);
}

TEST(ErrorEllipseTest, NinetyFivePercentScaleIsTheChiSquareQuantile) {
  EXPECT_NEAR(kEllipse95Scale * kEllipse95Scale, ChiSquareQuantile(0.95, 2), 1e-9);
}

TEST(ErrorEllipseTest, FewerThanTwoErrorsGiveNaN) {
  const ErrorEllipse e = ErrorEllipseOf({Eigen::Vector2d(1, 2)});
  EXPECT_EQ(e.n, 1);
  EXPECT_TRUE(std::isnan(e.semi_major_m));
}

}  // namespace
}  // namespace boresight
