// ThetaModelResidual (a time-varying theta) around CollinearityResidual against an
// autodiff twin that forms theta = theta0 + sum_j basis_j term_j itself and hands it to
// the collinearity twin, and against ceres::GradientChecker, over the edge pixels with a
// drift + orbital basis; with all terms zero it is the plain residual bit for bit.
#include "residuals/theta_model_residual.h"

#include <ceres/autodiff_cost_function.h>
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "residuals/collinearity_residual.h"
#include "tests/residuals/collinearity_twin.h"
#include "tests/residuals/residual_test_util.h"

namespace boresight {
namespace testing {
namespace {

constexpr int kTerms = 3;  // rate, cos1, sin1
constexpr int kWidth = 3 * (1 + kTerms);

struct ThetaModelTwin {
  PinholeCamera camera;
  MeasuredPose pose;
  PixelObservation observation;
  std::vector<double> basis;

  template <typename T>
  bool operator()(const T* coefficients, const T* focal_rel, const T* interior,
                  const T* delta, const T* dr, const T* point, T* residual) const {
    T theta[3];
    for (int a = 0; a < 3; ++a) {
      theta[a] = coefficients[a];
      for (int j = 0; j < kTerms; ++j)
        theta[a] += basis[j] * coefficients[3 * (j + 1) + a];
    }
    const CollinearityTwin plain{camera, pose, observation};
    return plain(theta, focal_rel, interior, delta, dr, point, residual);
  }
};

struct Blocks {
  Eigen::Matrix<double, kWidth, 1> coefficients;
  double focal_rel = 1e-3;
  InteriorVector interior = InteriorVector::Zero();
  Eigen::Vector3d delta, dr, point;
  std::vector<const double*> Pointers() const {
    return {coefficients.data(), &focal_rel, interior.data(),
            delta.data(),        dr.data(),  point.data()};
  }
};

// 40 days into a campaign at u = 130 deg: the rate moves theta by 40 x its value.
const std::vector<double> kBasis = {40.0, std::cos(130.0 * kDeg), std::sin(130.0 * kDeg)};

Blocks AtPixel(const Scene& scene, const Eigen::Vector2d& pixel) {
  Blocks b;
  // theta0 and terms whose sum at this basis is the scene's true theta.
  const Eigen::Vector3d rate = Eigen::Vector3d(0.05, -0.03, 0.2) * kArcsec;
  const Eigen::Vector3d cos1 = Eigen::Vector3d(1.5, -2.0, 3.0) * kArcsec;
  const Eigen::Vector3d sin1 = Eigen::Vector3d(-1.0, 0.5, 2.0) * kArcsec;
  b.coefficients << scene.theta - kBasis[0] * rate - kBasis[1] * cos1 - kBasis[2] * sin1,
      rate, cos1, sin1;
  b.focal_rel = scene.focal_rel;
  b.delta = scene.delta;
  b.dr = scene.position_correction;
  b.point = scene.PointAtPixel(pixel, 690e3);
  return b;
}

TEST(ThetaModelResidualTest, MatchesTwinAndGradientCheckerAtTheEdges) {
  const Scene scene =
      MakeScene(Eigen::Vector3d(1, -2, 3) * kArcmin, 1e-3,
                Eigen::Vector3d(2, -3, 5) * kArcsec, Eigen::Vector3d(1.5, -2.0, 0.7));
  int cases = 0;
  for (const Eigen::Vector2d& pixel : EdgePixels()) {
    SCOPED_TRACE(std::to_string(pixel.x()) + "," + std::to_string(pixel.y()));
    const Blocks b = AtPixel(scene, pixel);
    const PixelObservation obs{pixel.x() + 0.4, pixel.y() - 0.25, 0.3};
    const ThetaModelResidual residual(
        std::make_unique<CollinearityResidual>(scene.camera, scene.pose, obs), kBasis);
    ASSERT_EQ(residual.parameter_block_sizes()[0], kWidth);
    const ceres::AutoDiffCostFunction<ThetaModelTwin, 2, kWidth, 1, 7, 3, 3, 3> twin(
        new ThetaModelTwin{scene.camera, scene.pose, obs, kBasis});
    // The twin's angle-axis path rounds differently from the analytic one at ~1e-10.
    ExpectMatchesTwin(residual, twin, b.Pointers(), 1e-9, 1e-8, 1.0);
    ceres::NumericDiffOptions options;
    options.ridders_relative_initial_step_size = 1e-5;
    ExpectGradientCheckerPasses(residual, b.Pointers(), 1e-6, options, 1.0);
    ++cases;
  }
  EXPECT_EQ(cases, 5);
}

TEST(ThetaModelResidualTest, TheCoefficientColumnsAreTheThetaColumnsTimesTheBasis) {
  const Scene scene =
      MakeScene(Eigen::Vector3d(1, 2, 3) * kArcmin, 1e-3,
                Eigen::Vector3d(2, -3, 5) * kArcsec, Eigen::Vector3d(1.5, -2.0, 0.7));
  const Blocks b = AtPixel(scene, Eigen::Vector2d(10, 11000));
  const PixelObservation obs{12.0, 10990.0, 0.3};
  const ThetaModelResidual model(
      std::make_unique<CollinearityResidual>(scene.camera, scene.pose, obs), kBasis);
  const Evaluation a = EvaluateAll(model, b.Pointers());
  // The plain residual at the combined theta.
  Eigen::Vector3d theta = b.coefficients.head<3>();
  for (int j = 0; j < kTerms; ++j)
    theta += kBasis[j] * b.coefficients.segment<3>(3 * (j + 1));
  std::vector<const double*> plain_blocks = b.Pointers();
  plain_blocks[0] = theta.data();
  const CollinearityResidual plain(scene.camera, scene.pose, obs);
  const Evaluation p = EvaluateAll(plain, plain_blocks);
  ASSERT_TRUE(a.ok && p.ok);
  EXPECT_EQ(a.residuals, p.residuals);
  EXPECT_EQ(RowMajorMatrix(a.jacobians[0].leftCols(3)), p.jacobians[0]);
  for (int j = 0; j < kTerms; ++j)
    EXPECT_EQ(RowMajorMatrix(a.jacobians[0].middleCols(3 * (j + 1), 3)),
              RowMajorMatrix(kBasis[j] * p.jacobians[0]))
        << "term " << j;
  for (int k = 1; k < 6; ++k) EXPECT_EQ(a.jacobians[k], p.jacobians[k]) << "block " << k;
  // Only the coefficients' Jacobian asked for: the same columns.
  RowMajorMatrix j0 = RowMajorMatrix::Zero(2, kWidth);
  double* jacobians[6] = {j0.data(), nullptr, nullptr, nullptr, nullptr, nullptr};
  Eigen::Vector2d r;
  ASSERT_TRUE(model.Evaluate(b.Pointers().data(), r.data(), jacobians));
  EXPECT_EQ(j0, a.jacobians[0]);
}

}  // namespace
}  // namespace testing
}  // namespace boresight
