// EvaluateJacobianCrs against Ceres' Problem::Evaluate on one problem with every case it
// handles: a manifold block, a held block, a block left out of the list, a concave loss
// (Cauchy: no curvature term) and a convex one (rho'' > 0: Triggs' alpha term), on one
// thread and two.
#include "ba/estimation/jacobian_crs.h"

#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include <random>

namespace boresight {
namespace {

// r = M x + N y + c, two or three rows, on a 4-vector x and a 3-vector y.
struct Affine {
  Eigen::Matrix<double, 3, 4> m;
  Eigen::Matrix3d n;
  Eigen::Vector3d c;
  template <typename T>
  bool operator()(const T* x, const T* y, T* r) const {
    for (int a = 0; a < 3; ++a) {
      r[a] = T(c[a]);
      for (int b = 0; b < 4; ++b) r[a] += m(a, b) * x[b];
      for (int b = 0; b < 3; ++b) r[a] += n(a, b) * y[b] * y[b];
    }
    return true;
  }
};

// rho(s) = s + s^2 / 4: rho' = 1 + s / 2, rho'' = 1/2 > 0.
class ConvexLoss final : public ceres::LossFunction {
 public:
  void Evaluate(double s, double rho[3]) const override {
    rho[0] = s + 0.25 * s * s;
    rho[1] = 1.0 + 0.5 * s;
    rho[2] = 0.5;
  }
};

Eigen::MatrixXd Dense(const ceres::CRSMatrix& j) {
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(j.num_rows, j.num_cols);
  for (int r = 0; r < j.num_rows; ++r)
    for (int i = j.rows[r]; i < j.rows[r + 1]; ++i) d(r, j.cols[i]) += j.values[i];
  return d;
}

TEST(JacobianCrsTest, EqualsCeresEvaluateWithManifoldsLossesAndHeldBlocks) {
  std::mt19937_64 rng(9);
  std::normal_distribution<double> n(0.0, 1.0);
  double quaternion[4] = {0.9, 0.1, -0.3, 0.2}, x[3][4] = {}, y[4][3] = {}, held[4] = {};
  const double norm = Eigen::Map<Eigen::Vector4d>(quaternion).norm();
  for (double& q : quaternion) q /= norm;
  for (auto& v : x)
    for (double& e : v) e = n(rng);
  for (auto& v : y)
    for (double& e : v) e = n(rng);
  for (double& e : held) e = n(rng);
  ceres::Problem problem;
  ceres::LossFunction* losses[] = {nullptr, new ceres::CauchyLoss(0.5), new ConvexLoss};
  ceres::Problem::Options options;
  int k = 0;
  const auto add = [&](double* a, double* b) {
    auto* f = new Affine;
    for (int i = 0; i < 12; ++i) f->m(i / 4, i % 4) = n(rng);
    for (int i = 0; i < 9; ++i) f->n(i / 3, i % 3) = n(rng);
    for (int i = 0; i < 3; ++i) f->c[i] = 3.0 * n(rng);
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Affine, 3, 4, 3>(f),
                             losses[k++ % 3], a, b);
  };
  for (int i = 0; i < 4; ++i) add(quaternion, y[i]);
  for (int i = 0; i < 3; ++i)
    for (int v = 0; v < 4; ++v) add(x[i], y[v]);
  add(held, y[0]);
  problem.SetManifold(quaternion, new ceres::QuaternionManifold);
  problem.SetManifold(x[1], new ceres::SubsetManifold(4, {0, 3}));
  problem.SetParameterBlockConstant(held);
  // Columns: y[3], quaternion, x[0], x[1], y[0..2]; x[2] is left out (held).
  std::vector<double*> blocks = {y[3], quaternion, x[0], x[1], y[0], y[1], y[2]};

  ceres::Problem::EvaluateOptions eval;
  eval.parameter_blocks = blocks;
  ceres::CRSMatrix expected;
  ASSERT_TRUE(problem.Evaluate(eval, nullptr, nullptr, nullptr, &expected));
  ceres::CRSMatrix one, two;
  ASSERT_TRUE(EvaluateJacobianCrs(&problem, blocks, 1, &one));
  ASSERT_TRUE(EvaluateJacobianCrs(&problem, blocks, 2, &two));
  ASSERT_EQ(one.num_rows, expected.num_rows);
  ASSERT_EQ(one.num_cols, expected.num_cols);
  EXPECT_EQ(one.num_cols, 3 + 3 + 4 + 2 + 9);
  const Eigen::MatrixXd want = Dense(expected), got = Dense(one);
  // The same products in another order (autodiff's and the manifold's): 1e-14 of the
  // largest entry.
  EXPECT_LE((got - want).cwiseAbs().maxCoeff(), 1e-14 * want.cwiseAbs().maxCoeff())
      << got << "\n\n"
      << want;
  EXPECT_EQ(one.rows, two.rows);
  EXPECT_EQ(one.cols, two.cols);
  EXPECT_EQ(one.values, two.values);  // bit for bit on two threads
}

// A cost function that fails, or gives a non-finite value, fails the evaluation.
struct Failing {
  bool fail;
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = fail ? x[0] / T(0.0) * T(0.0) : x[0];
    return true;
  }
};

TEST(JacobianCrsTest, ANonFiniteValueFails) {
  double x[1] = {1.0};
  ceres::Problem problem;
  problem.AddResidualBlock(
      new ceres::AutoDiffCostFunction<Failing, 1, 1>(new Failing{true}), nullptr, x);
  ceres::CRSMatrix j;
  EXPECT_FALSE(EvaluateJacobianCrs(&problem, {x}, 1, &j));
}

}  // namespace
}  // namespace boresight
