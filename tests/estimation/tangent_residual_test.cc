// One residual block's evaluation (tangent_residual.h) against Ceres' own: a problem of
// that block alone, evaluated by Problem::Evaluate (cost, residuals and the Jacobian in
// tangent space, loss corrected), with a quaternion block, a held block and a plain one,
// under no loss, a Cauchy loss and a convex one (rho'' > 0: the correction's alpha
// term); a supplied PlusJacobian gives the same bits as one found; a failing cost
// function and a non-finite residual are refused.
#include "ba/estimation/tangent_residual.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace boresight {
namespace {

// Three residuals of a unit quaternion q (4), a held 2-block h and a free 2-block x.
struct Mixed {
  double scale = 1.0;
  template <typename T>
  bool operator()(const T* q, const T* h, const T* x, T* r) const {
    const T v[3] = {x[0], x[1], h[0]};
    T rotated[3];
    ceres::UnitQuaternionRotatePoint(q, v, rotated);
    r[0] = T(scale) * (rotated[0] - T(0.3) + h[1] * x[1]);
    r[1] = T(scale) * (rotated[1] + T(0.2));
    r[2] = T(scale) * (rotated[2] * x[0] - T(0.1));
    return true;
  }
};

// rho(s) = s + s^2 / 4: convex, rho'' > 0 (Ceres' own losses have rho'' <= 0).
class Convex : public ceres::LossFunction {
 public:
  void Evaluate(double s, double rho[3]) const override {
    rho[0] = s + 0.25 * s * s;
    rho[1] = 1.0 + 0.5 * s;
    rho[2] = 0.5;
  }
};

struct Fails : public ceres::SizedCostFunction<1, 2> {
  bool Evaluate(double const* const*, double*, double**) const override { return false; }
};

struct Blocks {
  double q[4] = {0.9, 0.1, -0.3, 0.2};
  double h[2] = {0.7, -0.4};
  double x[2] = {1.2, 0.5};
  Blocks() {
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (double& v : q) v /= n;
  }
};

void ExpectMatchesCeres(const ceres::LossFunction* loss_for_us,
                        ceres::LossFunction* loss_for_ceres) {
  Blocks b;
  auto* cost = new ceres::AutoDiffCostFunction<Mixed, 3, 4, 2, 2>(new Mixed{2.0});
  ceres::Problem::Options po;
  po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  problem.AddResidualBlock(cost, loss_for_ceres, b.q, b.h, b.x);
  problem.SetManifold(b.q, new ceres::QuaternionManifold);
  problem.SetParameterBlockConstant(b.h);

  ceres::Problem::EvaluateOptions eval;
  eval.parameter_blocks = {b.q, b.x};
  double ceres_cost = 0.0;
  std::vector<double> residuals;
  ceres::CRSMatrix crs;
  ASSERT_TRUE(problem.Evaluate(eval, &ceres_cost, &residuals, nullptr, &crs));
  ASSERT_EQ(crs.num_rows, 3);
  ASSERT_EQ(crs.num_cols, 3 + 2);

  const ceres::QuaternionManifold manifold;
  TangentParameter params[3];
  params[0] = {b.q, true, 4, 3, &manifold, nullptr};
  params[1] = {b.h, false, 2, 2, nullptr, nullptr};
  params[2] = {b.x, true, 2, 2, nullptr, nullptr};
  TangentResidual t;
  ASSERT_TRUE(t.Evaluate(*cost, loss_for_us, params, 3, true));
  EXPECT_NEAR(t.half_rho(), ceres_cost, 1e-15 * ceres_cost);
  ASSERT_EQ(t.rows(), 3);
  for (int a = 0; a < 3; ++a) {
    // Ceres' Evaluate returns the residuals as its Corrector scales them.
    EXPECT_NEAR(t.residual()[a], residuals[a], 1e-14 * std::abs(residuals[a]) + 1e-16)
        << a;
    for (int i = crs.rows[a]; i < crs.rows[a + 1]; ++i) {
      const int c = crs.cols[i];
      const double ours = c < 3 ? t.jacobian(0)[a * 3 + c] : t.jacobian(2)[a * 2 + c - 3];
      EXPECT_NEAR(ours, crs.values[i], 1e-14 * std::abs(crs.values[i]) + 1e-16)
          << a << "," << c;
    }
  }
  EXPECT_EQ(t.jacobian(1), nullptr);  // held

  // The caller's PlusJacobian: the same bits.
  RowMajorMatrix plus(4, 3);
  ASSERT_TRUE(manifold.PlusJacobian(b.q, plus.data()));
  params[0].plus = &plus;
  TangentResidual given;
  ASSERT_TRUE(given.Evaluate(*cost, loss_for_us, params, 3, true));
  for (int v = 0; v < 9; ++v) EXPECT_EQ(given.jacobian(0)[v], t.jacobian(0)[v]);

  // Without Jacobians: the same cost, the residuals unscaled.
  TangentResidual value;
  ASSERT_TRUE(value.Evaluate(*cost, loss_for_us, params, 3, false));
  EXPECT_EQ(value.half_rho(), t.half_rho());
}

TEST(TangentResidualTest, MatchesCeresEvaluateWithoutALoss) {
  ExpectMatchesCeres(nullptr, nullptr);
}

TEST(TangentResidualTest, MatchesCeresEvaluateUnderACauchyLoss) {
  ceres::CauchyLoss loss(0.5);  // |r|^2 ~ 3 >> 0.25: the loss's outer branch
  ExpectMatchesCeres(&loss, &loss);
}

TEST(TangentResidualTest, MatchesCeresEvaluateUnderAConvexLoss) {
  Convex loss;
  ExpectMatchesCeres(&loss, &loss);
}

TEST(TangentResidualTest, RefusesAFailingCostAndANonFiniteResidual) {
  Blocks b;
  TangentParameter x{b.x, true, 2, 2, nullptr, nullptr};
  TangentResidual t;
  Fails fails;
  EXPECT_FALSE(t.Evaluate(fails, nullptr, &x, 1, true));
  const std::unique_ptr<ceres::CostFunction> huge(
      new ceres::AutoDiffCostFunction<Mixed, 3, 4, 2, 2>(new Mixed{INFINITY}));
  TangentParameter params[3] = {{b.q, true, 4, 4, nullptr, nullptr},
                                {b.h, false, 2, 2, nullptr, nullptr},
                                {b.x, true, 2, 2, nullptr, nullptr}};
  EXPECT_FALSE(t.Evaluate(*huge, nullptr, params, 3, false));
  EXPECT_FALSE(t.Evaluate(*huge, nullptr, params, 3, true));
}

}  // namespace
}  // namespace boresight
