// JointAttitudePriorResidual and JointSqrtInformation: the cost is the Gaussian's
// 1/2 x^T Sigma^-1 x (checked against an LDLT solve, an independent computation), the
// Jacobians pass GradientChecker, and a singular covariance (two exposures sharing one
// attitude) is floored, not inverted into infinities.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>
#include <vector>

#include "residuals/joint_attitude_prior_residual.h"
#include "tests/residuals/residual_test_util.h"

namespace boresight {
namespace testing {
namespace {

// An exposure-like covariance: a Gauss-Markov part sigma^2 exp(-|dt|/tau) per axis over
// epochs 7 s apart (tau 60 s) plus a small white part, n exposures.
Eigen::MatrixXd GaussMarkovCovariance(int n, double white_rad) {
  const Eigen::Vector3d gm(2e-6, 3e-6, 1e-5);  // rad: ~0.4, 0.6, 2 arcsec
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(3 * n, 3 * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int a = 0; a < 3; ++a)
        s(3 * i + a, 3 * j + a) = gm[a] * gm[a] * std::exp(-7.0 * std::abs(i - j) / 60.0);
  s.diagonal().array() += white_rad * white_rad;
  return s;
}

TEST(JointAttitudePriorTest, CostIsTheGaussiansQuadraticFormAndJacobiansCheck) {
  const int n = 4;
  const Eigen::MatrixXd sigma = GaussMarkovCovariance(n, 1e-6);
  Eigen::MatrixXd w;
  int floored = -1;
  ASSERT_TRUE(JointSqrtInformation(sigma, 1e-24, &w, &floored));
  EXPECT_EQ(floored, 0);
  // W^T W = Sigma^-1: W Sigma W^T = I.
  EXPECT_LT((w * sigma * w.transpose() - Eigen::MatrixXd::Identity(3 * n, 3 * n)).norm(),
            1e-9);
  const JointAttitudePriorResidual residual(w);
  std::mt19937 rng(7);
  std::normal_distribution<double> normal(0.0, 3e-6);
  std::vector<Eigen::Vector3d> deltas(n);
  Eigen::VectorXd x(3 * n);
  for (int j = 0; j < n; ++j) {
    deltas[j] = Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
    x.segment<3>(3 * j) = deltas[j];
  }
  std::vector<const double*> blocks;
  for (const Eigen::Vector3d& d : deltas) blocks.push_back(d.data());
  const Evaluation e = EvaluateAll(residual, blocks);
  ASSERT_TRUE(e.ok);
  const double quadratic = x.dot(sigma.ldlt().solve(x));
  EXPECT_NEAR(e.residuals.squaredNorm(), quadratic, 1e-9 * quadratic);
  ExpectGradientCheckerPasses(residual, blocks, 1e-6);
}

TEST(JointAttitudePriorTest, ASharedAttitudeIsFlooredNotInverted) {
  // Exposures 0 and 1 at one epoch: identical rows, the difference has no variance.
  Eigen::MatrixXd sigma = GaussMarkovCovariance(3, 0.0);
  sigma.row(3 * 1 + 0) = sigma.row(0);
  sigma.row(3 * 1 + 1) = sigma.row(1);
  sigma.row(3 * 1 + 2) = sigma.row(2);
  sigma.col(3 * 1 + 0) = sigma.col(0);
  sigma.col(3 * 1 + 1) = sigma.col(1);
  sigma.col(3 * 1 + 2) = sigma.col(2);
  Eigen::MatrixXd w;
  int floored = 0;
  const double floor = 1e-18;  // (1e-9 rad)^2
  ASSERT_TRUE(JointSqrtInformation(sigma, floor, &w, &floored));
  EXPECT_EQ(floored, 3);  // the three axes of delta_0 - delta_1
  EXPECT_TRUE(w.allFinite());
  // The unit combination (delta_0 - delta_1) / sqrt(2) gets the floor's sd, 1e-9 rad:
  // x = 0.5e-9 (e_0 - e_1) lies in it with length 1e-9 / sqrt(2), so |W x| = 1 / sqrt(2).
  Eigen::VectorXd x = Eigen::VectorXd::Zero(9);
  x[0] = 0.5e-9;
  x[3] = -0.5e-9;
  EXPECT_NEAR((w * x).norm(), std::sqrt(0.5), 1e-6);
}

TEST(JointAttitudePriorTest, NotACovarianceIsRefused) {
  Eigen::MatrixXd w;
  int floored = 0;
  Eigen::MatrixXd asymmetric = GaussMarkovCovariance(2, 1e-6);
  asymmetric(0, 4) += 1e-12;
  EXPECT_FALSE(JointSqrtInformation(asymmetric, 1e-24, &w, &floored));
  Eigen::MatrixXd negative = -GaussMarkovCovariance(2, 1e-6);
  EXPECT_FALSE(JointSqrtInformation(negative, 1e-24, &w, &floored));
  Eigen::MatrixXd nan = GaussMarkovCovariance(2, 1e-6);
  nan(2, 2) = NAN;
  EXPECT_FALSE(JointSqrtInformation(nan, 1e-24, &w, &floored));
}

}  // namespace
}  // namespace testing
}  // namespace boresight
