// The prior residuals against autodiff twins written here (the point prior's
// east/north/up frame built from cross products, not from wgs84.h) and
// ceres::GradientChecker.
#include "residuals/prior_residuals.h"

#include <ceres/autodiff_cost_function.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <memory>

#include "ba/geometry/wgs84.h"
#include "tests/residuals/residual_test_util.h"

namespace boresight {
namespace testing {
namespace {

struct PointPriorTwin {
  Eigen::Vector3d point0;
  Eigen::Vector3d east, north, up, sigma;
  template <typename T>
  bool operator()(const T* point, T* residual) const {
    T d[3];
    for (int i = 0; i < 3; ++i) d[i] = point[i] - point0[i];
    const Eigen::Vector3d* axes[3] = {&east, &north, &up};
    for (int k = 0; k < 3; ++k) {
      residual[k] =
          ((*axes[k])[0] * d[0] + (*axes[k])[1] * d[1] + (*axes[k])[2] * d[2]) / sigma[k];
    }
    return true;
  }
};

PointPriorTwin MakePointTwin(const Eigen::Vector3d& point0, double lat, double lon,
                             const Eigen::Vector3d& sigma) {
  PointPriorTwin t;
  t.point0 = point0;
  t.up = Eigen::Vector3d(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon),
                         std::sin(lat));
  t.east = Eigen::Vector3d::UnitZ().cross(t.up).normalized();
  t.north = t.up.cross(t.east);
  t.sigma = sigma;
  return t;
}

template <int N>
struct ScaledTwin {  // r = x / sigma, per component
  Eigen::Matrix<double, N, 1> sigma;
  template <typename T>
  bool operator()(const T* x, T* residual) const {
    for (int i = 0; i < N; ++i) residual[i] = x[i] / sigma[i];
    return true;
  }
};

TEST(PointPriorResidualTest, MatchesTwinAndGradientChecker) {
  const Eigen::Vector3d sigma(1.0, 0.33, 2.0);
  for (double lat_deg : {0.0, 50.0, -45.0, 89.9}) {
    for (double lon_deg : {0.0, 10.0, -170.0}) {
      const double lat = lat_deg * kDeg, lon = lon_deg * kDeg;
      const Eigen::Vector3d point0 = EcefFromGeodetic(Geodetic{lat, lon, 150.0});
      const Eigen::Vector3d point = point0 + Eigen::Vector3d(0.7, -1.3, 2.1);
      const PointPriorResidual residual(point0, lat, lon, sigma);
      const PointPriorResidual from_matrix(point0, EcefFromEnu(lat, lon), sigma);
      ceres::AutoDiffCostFunction<PointPriorTwin, 3, 3> twin(
          new PointPriorTwin(MakePointTwin(point0, lat, lon, sigma)));
      const std::vector<const double*> blocks = {point.data()};
      ExpectMatchesTwin(residual, twin, blocks, 1e-9, 1e-9);
      ExpectMatchesTwin(from_matrix, twin, blocks, 1e-9, 1e-9);
      ExpectGradientCheckerPasses(residual, blocks, 1e-6);
    }
  }
}

TEST(PointPriorResidualTest, WhitensEastNorthUp) {
  const double lat = 50 * kDeg, lon = 10 * kDeg;
  const Eigen::Vector3d point0 = EcefFromGeodetic(Geodetic{lat, lon, 0.0});
  const Eigen::Matrix3d enu = EcefFromEnu(lat, lon);
  const PointPriorResidual residual(point0, lat, lon, Eigen::Vector3d(1.0, 2.0, 4.0));
  // 3 m north is 1.5 sigma north and nothing else.
  const Eigen::Vector3d point = point0 + 3.0 * enu.col(1);
  const double* blocks[] = {point.data()};
  Eigen::Vector3d r;
  ASSERT_TRUE(residual.Evaluate(blocks, r.data(), nullptr));
  EXPECT_LT((r - Eigen::Vector3d(0, 1.5, 0)).norm(), 1e-9);
}

TEST(AttitudePriorResidualTest, MatchesTwinAndGradientChecker) {
  const Eigen::Vector3d sigma = Eigen::Vector3d(0.4, 0.4, 4.0) * kArcsec;
  const AttitudePriorResidual residual(sigma);
  ceres::AutoDiffCostFunction<ScaledTwin<3>, 3, 3> twin(new ScaledTwin<3>{sigma});
  for (const Eigen::Vector3d& delta : std::vector<Eigen::Vector3d>{
           Eigen::Vector3d::Zero(), Eigen::Vector3d(0.3, -0.5, 6.0) * kArcsec,
           Eigen::Vector3d(1e-6, 1e-3, -0.02)}) {
    const std::vector<const double*> blocks = {delta.data()};
    ExpectMatchesTwin(residual, twin, blocks, 1e-9, 1e-9);
    ExpectGradientCheckerPasses(residual, blocks, 1e-6);
  }
}

TEST(PositionPriorResidualTest, MatchesTwinAndGradientChecker) {
  const PositionPriorResidual residual(2.0);
  ceres::AutoDiffCostFunction<ScaledTwin<3>, 3, 3> twin(
      new ScaledTwin<3>{Eigen::Vector3d::Constant(2.0)});
  for (const Eigen::Vector3d& dr :
       {Eigen::Vector3d::Zero().eval(), Eigen::Vector3d(1.5, -2.0, 0.7)}) {
    const std::vector<const double*> blocks = {dr.data()};
    ExpectMatchesTwin(residual, twin, blocks, 1e-9, 1e-9);
    ExpectGradientCheckerPasses(residual, blocks, 1e-6);
  }
}

TEST(FocalPriorResidualTest, MatchesTwinAndGradientChecker) {
  const FocalPriorResidual residual(2.5e-3);
  ceres::AutoDiffCostFunction<ScaledTwin<1>, 1, 1> twin(
      new ScaledTwin<1>{Eigen::Matrix<double, 1, 1>(2.5e-3)});
  for (double df : {0.0, 2.5e-3, -1e-6}) {
    const std::vector<const double*> blocks = {&df};
    ExpectMatchesTwin(residual, twin, blocks, 1e-9, 1e-9);
    ExpectGradientCheckerPasses(residual, blocks, 1e-6);
  }
}

}  // namespace
}  // namespace testing
}  // namespace boresight
