// GaussianPriorResidual against an autodiff twin that whitens with the inverse
// covariance's Cholesky factor computed independently (Eigen LDLT of the full inverse),
// GradientChecker, and the held-component case (zero rows, finite W); the block prior of
// a theta model's [theta0; terms] against the same whitening done by hand.
#include "residuals/gaussian_prior_residual.h"

#include <ceres/autodiff_cost_function.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "tests/residuals/residual_test_util.h"

namespace boresight {
namespace testing {
namespace {

struct PriorTwin {
  Eigen::Vector3d mean;
  Eigen::Matrix3d w;
  template <typename T>
  bool operator()(const T* x, T* r) const {
    for (int i = 0; i < 3; ++i) {
      r[i] = T(0.0);
      for (int j = 0; j < 3; ++j) r[i] += w(i, j) * (x[j] - mean[j]);
    }
    return true;
  }
};

Eigen::Matrix3d Covariance() {
  // sd 1", 2", 50" with correlations 0.3, -0.2, 0.6: the shape of a calibration.
  const Eigen::Vector3d sd(1.0 * kArcsec, 2.0 * kArcsec, 50.0 * kArcsec);
  Eigen::Matrix3d corr;
  corr << 1.0, 0.3, -0.2, 0.3, 1.0, 0.6, -0.2, 0.6, 1.0;
  return sd.asDiagonal() * corr * sd.asDiagonal();
}

TEST(GaussianPriorResidualTest, WhitensTheCovariance) {
  const Eigen::Matrix3d cov = Covariance();
  Eigen::Matrix3d w;
  ASSERT_TRUE(SqrtInformationOf(cov, Eigen::Vector3i::Zero(), &w));
  // W cov W^T = I: the residual has unit covariance.
  EXPECT_LT((w * cov * w.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-9);
  const Eigen::Vector3d mean(10 * kArcsec, -3 * kArcsec, 100 * kArcsec);
  const GaussianPriorResidual residual(mean, w);
  ceres::AutoDiffCostFunction<PriorTwin, 3, 3> twin(new PriorTwin{mean, w});
  for (const Eigen::Vector3d& theta : EdgeThetas()) {
    const std::vector<const double*> blocks = {theta.data()};
    ExpectMatchesTwin(residual, twin, blocks, 1e-9, 1e-12);
    ExpectGradientCheckerPasses(residual, blocks, 1e-7);
    const Evaluation e = EvaluateAll(residual, blocks);
    // Squared norm = Mahalanobis distance, computed the independent way.
    const Eigen::Vector3d d = theta - mean;
    EXPECT_NEAR(e.residuals.squaredNorm(), d.dot(cov.ldlt().solve(d)),
                1e-9 * (1.0 + e.residuals.squaredNorm()));
  }
}

TEST(GaussianPriorResidualTest, HeldComponentsGetZeroRowsAndColumns) {
  Eigen::Matrix3d cov = Covariance();
  cov.row(2).setZero();
  cov.col(2).setZero();  // t3 held: the calibration file leaves its sd empty
  Eigen::Matrix3d w;
  ASSERT_TRUE(SqrtInformationOf(cov, Eigen::Vector3i(0, 0, 1), &w));
  EXPECT_EQ(w.row(2).norm(), 0.0);
  EXPECT_EQ(w.col(2).norm(), 0.0);
  const Eigen::Matrix2d sub = cov.topLeftCorner<2, 2>();
  EXPECT_LT((w.topLeftCorner<2, 2>() * sub * w.topLeftCorner<2, 2>().transpose() -
             Eigen::Matrix2d::Identity())
                .norm(),
            1e-9);
}

TEST(GaussianPriorResidualTest, RejectsANonPositiveCovariance) {
  Eigen::Matrix3d w;
  EXPECT_FALSE(SqrtInformationOf(Eigen::Matrix3d::Zero(), Eigen::Vector3i::Zero(), &w));
  Eigen::Matrix3d cov = Covariance();
  cov(0, 1) = cov(1, 0) = 10.0 * std::sqrt(cov(0, 0) * cov(1, 1));  // |corr| > 1
  EXPECT_FALSE(SqrtInformationOf(cov, Eigen::Vector3i::Zero(), &w));
  cov = Covariance();
  cov(0, 1) += 1e-3;  // not symmetric
  EXPECT_FALSE(SqrtInformationOf(cov, Eigen::Vector3i::Zero(), &w));
}

// A 9-wide block [theta0; rate; cos1] with theta0-rate correlations of a campaign: the
// block prior whitens it (W cov W^T = I on the free part), its squared norm is the
// Mahalanobis distance by LDLT, its Jacobian is W (GradientChecker), and holding t3 in
// every term zeroes rows and columns 2, 5 and 8 only.
TEST(GaussianPriorResidualTest, TheBlockPriorWhitensAThetaModelsCovariance) {
  Eigen::MatrixXd a(9, 9);
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 9; ++j) a(i, j) = std::sin(1.0 + 3.0 * i + 7.0 * j);
  const Eigen::MatrixXd cov =
      (a * a.transpose() + 0.5 * Eigen::MatrixXd::Identity(9, 9)) * kArcsec * kArcsec;
  Eigen::MatrixXd w;
  ASSERT_TRUE(SqrtInformationOf(cov, std::vector<int>{}, &w));
  EXPECT_LT((w * cov * w.transpose() - Eigen::MatrixXd::Identity(9, 9)).norm(), 1e-8);
  Eigen::VectorXd mean(9), x(9);
  for (int i = 0; i < 9; ++i) {
    mean[i] = (10.0 - 3.0 * i) * kArcsec;
    x[i] = mean[i] + std::cos(2.0 * i) * 4.0 * kArcsec;
  }
  const GaussianBlockPriorResidual residual(mean, w);
  EXPECT_EQ(residual.num_residuals(), 9);
  const std::vector<const double*> blocks = {x.data()};
  ExpectGradientCheckerPasses(residual, blocks, 1e-7);
  const Evaluation e = EvaluateAll(residual, blocks);
  ASSERT_TRUE(e.ok);
  const Eigen::VectorXd d = x - mean;
  EXPECT_NEAR(e.residuals.squaredNorm(), d.dot(cov.ldlt().solve(d)),
              1e-8 * (1.0 + e.residuals.squaredNorm()));
  EXPECT_LT((Eigen::MatrixXd(e.jacobians[0]) - w).norm(), 1e-12 * w.norm());

  const std::vector<int> held = {2, 5, 8};
  Eigen::MatrixXd wh;
  ASSERT_TRUE(SqrtInformationOf(cov, held, &wh));
  for (int i = 0; i < 9; ++i) {
    const bool is_held = i % 3 == 2;
    EXPECT_EQ(wh.row(i).norm() == 0.0, is_held) << i;
    EXPECT_EQ(wh.col(i).norm() == 0.0, is_held) << i;
  }
  // On the free six, W is the whitening of the free part of cov.
  const std::vector<int> free = {0, 1, 3, 4, 6, 7};
  Eigen::MatrixXd sub(6, 6), wsub(6, 6);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      sub(i, j) = cov(free[i], free[j]);
      wsub(i, j) = wh(free[i], free[j]);
    }
  EXPECT_LT((wsub * sub * wsub.transpose() - Eigen::MatrixXd::Identity(6, 6)).norm(),
            1e-8);
}

}  // namespace
}  // namespace testing
}  // namespace boresight
