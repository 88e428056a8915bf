// HeightResidual against an autodiff twin that finds the geodetic latitude by the classic
// fixed-point iteration (independent of GeographicLib), and ceres::GradientChecker, from
// the equator to 89.9 deg, from below the ellipsoid to orbit height.
#include <ceres/autodiff_cost_function.h>
#include <gtest/gtest.h>

#include <cmath>

#include "ba/geometry/wgs84.h"
#include "residuals/height_residual.h"
#include "tests/residuals/residual_test_util.h"

namespace boresight {
namespace testing {
namespace {

struct HeightTwin {
  double height_m, sigma_m;
  template <typename T>
  bool operator()(const T* p, T* residual) const {
    using std::atan2, std::cos, std::sin, std::sqrt;
    const double a = 6378137.0, f = 1.0 / 298.257223563, e2 = f * (2.0 - f);
    const T rho = sqrt(p[0] * p[0] + p[1] * p[1]);
    // tan(lat) = (z + e2 N sin(lat)) / rho contracts by ~e2 per step: 12 steps reach
    // double precision, and the derivatives converge with the values.
    T lat = atan2(p[2], rho * (1.0 - e2));
    for (int i = 0; i < 12; ++i) {
      const T s = sin(lat);
      const T n = a / sqrt(1.0 - e2 * s * s);
      lat = atan2(p[2] + e2 * n * s, rho);
    }
    const T s = sin(lat);
    const T h = rho * cos(lat) + p[2] * s - a * sqrt(1.0 - e2 * s * s);
    residual[0] = (h - height_m) / sigma_m;
    return true;
  }
};

TEST(HeightResidualTest, MatchesTwinAndGradientChecker) {
  constexpr double kSigmaM = 10.0;
  constexpr double kHeight0 = 35.0;
  const HeightResidual residual(kHeight0, kSigmaM);
  ceres::AutoDiffCostFunction<HeightTwin, 1, 3> twin(new HeightTwin{kHeight0, kSigmaM});
  for (double lat_deg : {0.0, 50.0, -45.0, 89.9}) {
    for (double lon_deg : {0.0, 10.0, -170.0, 179.99}) {
      for (double h : {-100.0, 0.0, 40.0, 8848.0, 670e3}) {
        SCOPED_TRACE(std::to_string(lat_deg) + " " + std::to_string(lon_deg) + " " +
                     std::to_string(h));
        const Eigen::Vector3d point =
            EcefFromGeodetic(Geodetic{lat_deg * kDeg, lon_deg * kDeg, h});
        const std::vector<const double*> blocks = {point.data()};
        ExpectMatchesTwin(residual, twin, blocks, 1e-9, 1e-9);
        ExpectGradientCheckerPasses(residual, blocks, 1e-6);
        const Evaluation e = EvaluateAll(residual, blocks);
        EXPECT_NEAR(e.residuals[0], (h - kHeight0) / kSigmaM, 1e-9);
        const Eigen::Vector3d up = EcefFromEnu(lat_deg * kDeg, lon_deg * kDeg).col(2);
        EXPECT_LT((e.jacobians[0].transpose() - up / kSigmaM).norm(), 1e-12);
      }
    }
  }
}

TEST(HeightResidualTest, NonFinitePointIsRejected) {
  const HeightResidual residual(0.0, 1.0);
  const Eigen::Vector3d point(NAN, 0.0, 0.0);
  const double* blocks[] = {point.data()};
  double r = 5.0;
  EXPECT_FALSE(residual.Evaluate(blocks, &r, nullptr));
  EXPECT_EQ(r, 5.0);
}

}  // namespace
}  // namespace testing
}  // namespace boresight
