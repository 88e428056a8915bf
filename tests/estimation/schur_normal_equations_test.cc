// The batched Schur normal equations against an independent computation: Ceres'
// Problem::Evaluate (cost, gradient and Jacobian of the robustified problem in tangent
// space) and a dense solve of (J_s^T J_s + diag(d)) y = -J_s^T r on a toy network with
// every feature the batched step handles: more points than one batch seeing every
// camera (the direct path), points seeing two of the cameras (the scattered path), a
// point with a held coordinate (a 2-parameter tangent), a camera with a held component
// (SubsetManifold), a Huber loss, and a residual on the cameras only.
#include "ba/estimation/schur_normal_equations.h"

#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

namespace boresight {
namespace {

// A smooth camera-and-point measurement: two residuals of camera c (3) and point x (3).
struct Sighting {
  Eigen::Vector2d measured;
  template <typename T>
  bool operator()(const T* c, const T* x, T* r) const {
    const T depth = x[2] - c[2] + T(20.0);
    r[0] = (x[0] - c[0]) / depth * (T(1.0) + T(0.1) * c[1]) - T(measured.x());
    r[1] = (x[1] - c[1]) / depth + T(0.05) * c[0] * x[0] - T(measured.y());
    return true;
  }
};
// A prior on a 3-block.
struct Prior {
  Eigen::Vector3d value;
  template <typename T>
  bool operator()(const T* b, T* r) const {
    for (int i = 0; i < 3; ++i) r[i] = T(2.0) * (b[i] - T(value[i]));
    return true;
  }
};
// Two cameras' relative offset (a residual without a point).
struct Baseline {
  template <typename T>
  bool operator()(const T* a, const T* b, T* r) const {
    r[0] = a[0] - b[0] - T(1.5);
    return true;
  }
};

// A measurement through a shared block theta (the boresight angles' place): the
// camera's values moved by theta before the Sighting.
struct ThetaSighting {
  Eigen::Vector2d measured;
  template <typename T>
  bool operator()(const T* theta, const T* c, const T* x, T* r) const {
    const T moved[3] = {c[0] + T(0.3) * theta[0], c[1] + T(0.2) * theta[1] * x[0],
                        c[2] + T(0.1) * theta[2]};
    return Sighting{measured}(moved, x, r);
  }
};
// A point tied to theta alone.
struct Tie {
  Eigen::Vector3d value;
  template <typename T>
  bool operator()(const T* theta, const T* x, T* r) const {
    for (int i = 0; i < 3; ++i) r[i] = x[i] + T(0.5) * theta[i] - T(value[i]);
    return true;
  }
};

struct Toy {
  std::vector<Eigen::Vector3d> cameras, points;
  ceres::Problem problem;
  std::vector<double*> eliminated;
};

void MakeToy(Toy* toy) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  const int nc = 4, all_seeing = 70, pair_seeing = 9;
  for (int c = 0; c < nc; ++c) toy->cameras.emplace_back(2.0 * c, 0.3 * c, 0.1 * n(rng));
  for (int k = 0; k < all_seeing + pair_seeing; ++k)
    toy->points.emplace_back(n(rng), n(rng), n(rng));
  ceres::Problem& p = toy->problem;
  for (int k = 0; k < all_seeing + pair_seeing; ++k) {
    double* x = toy->points[k].data();
    for (int c = 0; c < nc; ++c) {
      if (k >= all_seeing && c != k % nc && c != (k + 1) % nc) continue;
      // Measurements off the toy's truth, so the residuals are not zero.
      auto* cost = new ceres::AutoDiffCostFunction<Sighting, 2, 3, 3>(
          new Sighting{Eigen::Vector2d(0.1 * n(rng), 0.1 * n(rng))});
      p.AddResidualBlock(cost, k % 5 == 0 ? new ceres::HuberLoss(0.05) : nullptr,
                         toy->cameras[c].data(), x);
    }
    p.AddResidualBlock(new ceres::AutoDiffCostFunction<Prior, 3, 3>(
                           new Prior{toy->points[k] + 0.2 * Eigen::Vector3d::Ones()}),
                       nullptr, x);
    toy->eliminated.push_back(x);
  }
  // Point 3 holds its height: a 2-parameter tangent (a group of its own).
  p.SetManifold(toy->points[3].data(), new ceres::SubsetManifold(3, {2}));
  // Camera 1 holds its second component; camera 0 is pinned by a prior.
  p.SetManifold(toy->cameras[1].data(), new ceres::SubsetManifold(3, {1}));
  p.AddResidualBlock(
      new ceres::AutoDiffCostFunction<Prior, 3, 3>(new Prior{toy->cameras[0]}), nullptr,
      toy->cameras[0].data());
  p.AddResidualBlock(new ceres::AutoDiffCostFunction<Baseline, 1, 3, 3>(new Baseline),
                     new ceres::CauchyLoss(0.5), toy->cameras[2].data(),
                     toy->cameras[3].data());
}

// Three passes of three cameras and a shared theta (the first reduced block, as the
// boresight angles are): a reduced system of three parts and three shared columns. In
// pass 0, 12 points see theta and all three cameras (a group on every column of its
// part: the direct path) and 6 two of them; in passes 1 and 2, 15 points each see two
// (the scattered path); one point is tied to theta alone (a group on shared columns
// only). A Cauchy baseline between two cameras of pass 1 (a point-free residual inside
// a part), a prior on theta (one on shared columns only), a held component of a camera
// of pass 2, Huber losses on some sightings. No camera is seen by more than half of the
// points, so only theta is shared. toy->cameras[0] is theta.
void MakePassesToy(Toy* toy) {
  std::mt19937_64 rng(17);
  std::normal_distribution<double> n(0.0, 1.0);
  ceres::Problem& p = toy->problem;
  toy->cameras.emplace_back(0.01, -0.02, 0.03);  // theta
  for (int c = 0; c < 9; ++c) toy->cameras.emplace_back(2.0 * c, 0.3 * c, 0.1 * n(rng));
  for (Eigen::Vector3d& c : toy->cameras) p.AddParameterBlock(c.data(), 3);
  double* theta = toy->cameras[0].data();
  p.AddResidualBlock(
      new ceres::AutoDiffCostFunction<Prior, 3, 3>(new Prior{Eigen::Vector3d::Zero()}),
      nullptr, theta);
  const std::vector<std::pair<int, int>> pass_points = {{12, 6}, {0, 15}, {0, 15}};
  toy->points.reserve(64);
  for (int pass = 0; pass < 3; ++pass) {
    const auto [all_seeing, pair_seeing] = pass_points[pass];
    for (int k = 0; k < all_seeing + pair_seeing; ++k) {
      toy->points.emplace_back(n(rng), n(rng), n(rng));
      double* x = toy->points.back().data();
      for (int c = 0; c < 3; ++c) {
        if (k >= all_seeing && c != k % 3 && c != (k + 1) % 3) continue;
        auto* cost = new ceres::AutoDiffCostFunction<ThetaSighting, 2, 3, 3, 3>(
            new ThetaSighting{Eigen::Vector2d(0.1 * n(rng), 0.1 * n(rng))});
        p.AddResidualBlock(cost, k % 4 == 0 ? new ceres::HuberLoss(0.05) : nullptr, theta,
                           toy->cameras[1 + 3 * pass + c].data(), x);
      }
      p.AddResidualBlock(new ceres::AutoDiffCostFunction<Prior, 3, 3>(new Prior{
                             toy->points.back() + 0.2 * Eigen::Vector3d::Ones()}),
                         nullptr, x);
      toy->eliminated.push_back(x);
    }
  }
  toy->points.emplace_back(0.5, -0.5, 1.0);
  p.AddResidualBlock(new ceres::AutoDiffCostFunction<Tie, 3, 3, 3>(
                         new Tie{Eigen::Vector3d(0.4, -0.6, 1.2)}),
                     nullptr, theta, toy->points.back().data());
  toy->eliminated.push_back(toy->points.back().data());
  p.AddResidualBlock(new ceres::AutoDiffCostFunction<Baseline, 1, 3, 3>(new Baseline),
                     new ceres::CauchyLoss(0.5), toy->cameras[5].data(),
                     toy->cameras[6].data());
  p.SetManifold(toy->cameras[8].data(), new ceres::SubsetManifold(3, {1}));
  // Pass 0's first camera pinned: the passes' cameras are otherwise free to slide.
  for (int pass = 0; pass < 3; ++pass)
    p.AddResidualBlock(new ceres::AutoDiffCostFunction<Prior, 3, 3>(
                           new Prior{toy->cameras[1 + 3 * pass]}),
                       nullptr, toy->cameras[1 + 3 * pass].data());
}

// The free reduced blocks (cameras, problem order) and then the points: the batched
// step's column order.
std::vector<double*> ColumnOrder(Toy* toy) {
  std::vector<double*> blocks;
  for (Eigen::Vector3d& c : toy->cameras)
    if (!toy->problem.IsParameterBlockConstant(c.data())) blocks.push_back(c.data());
  blocks.insert(blocks.end(), toy->eliminated.begin(), toy->eliminated.end());
  return blocks;
}

// Linearize and Solve against Ceres' Jacobian and a dense solve (the whole comparison).
void ExpectMatchesDense(Toy& toy) {
  SchurNormalEquations normal;
  std::string why;
  ASSERT_TRUE(normal.Init(&toy.problem, toy.eliminated, &why)) << why;
  double cost = 0.0;
  ASSERT_TRUE(normal.Linearize(&cost));

  ceres::Problem::EvaluateOptions eval;
  eval.parameter_blocks = ColumnOrder(&toy);
  double ceres_cost = 0.0;
  std::vector<double> residuals, gradient;
  ceres::CRSMatrix crs;
  ASSERT_TRUE(toy.problem.Evaluate(eval, &ceres_cost, &residuals, &gradient, &crs));
  EXPECT_NEAR(cost, ceres_cost, 1e-13 * ceres_cost);
  ASSERT_EQ(static_cast<int>(gradient.size()), normal.columns());
  const Eigen::Map<const Eigen::VectorXd> g(gradient.data(), normal.columns());
  EXPECT_LE((normal.Gradient() - g).norm(), 1e-12 * g.norm());

  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int r = 0; r < crs.num_rows; ++r)
    for (int i = crs.rows[r]; i < crs.rows[r + 1]; ++i) j(r, crs.cols[i]) = crs.values[i];
  const Eigen::VectorXd scale = normal.Scale();
  const Eigen::VectorXd expected_scale =
      (1.0 + j.colwise().norm().array()).inverse().matrix().transpose();
  EXPECT_LE((scale - expected_scale).norm(), 1e-12 * expected_scale.norm());
  const Eigen::MatrixXd js = j * scale.asDiagonal();
  EXPECT_LE((normal.ScaledDiagonal() - js.colwise().squaredNorm().transpose()).norm(),
            1e-12 * js.squaredNorm());

  // Three Levenberg-Marquardt diagonals, from a large radius (nearly Gauss-Newton) to a
  // small one (nearly gradient descent).
  const Eigen::Map<const Eigen::VectorXd> r(residuals.data(), crs.num_rows);
  for (double radius : {1e6, 1.0, 1e-3}) {
    const Eigen::VectorXd d =
        (normal.ScaledDiagonal().array().max(1e-6) / radius).matrix();
    Eigen::VectorXd y;
    ASSERT_TRUE(normal.Solve(d, &y)) << radius;
    Eigen::MatrixXd a = js.transpose() * js;
    a.diagonal() += d;
    const Eigen::VectorXd expected = a.ldlt().solve(-js.transpose() * r);
    EXPECT_LE((y - expected).norm(), 1e-9 * expected.norm()) << radius;
    // The linear model's decrease, 1/2 |r|^2 - 1/2 |r + J_s y|^2.
    const double model = 0.5 * r.squaredNorm() - 0.5 * (r + js * y).squaredNorm();
    EXPECT_NEAR(normal.ModelCostChange(y), model, 1e-9 * std::abs(model)) << radius;
  }
}

TEST(SchurNormalEquationsTest, CostGradientAndStepMatchADenseSolveOfCeresJacobian) {
  Toy toy;
  MakeToy(&toy);
  SchurNormalEquations normal;
  std::string why;
  ASSERT_TRUE(normal.Init(&toy.problem, toy.eliminated, &why)) << why;
  EXPECT_EQ(normal.reduced_columns(), 3 + 2 + 3 + 3);
  EXPECT_EQ(normal.columns(), 11 + 3 * 79 - 1);
  ExpectMatchesDense(toy);
}

// Points whose residuals touch no free reduced column: every camera held (no reduced
// system at all), and a point with its prior only (a group of zero columns).
TEST(SchurNormalEquationsTest, PointsWithoutReducedColumnsAndNoReducedSystem) {
  Toy toy;
  MakeToy(&toy);
  Eigen::Vector3d lone(0.5, -0.5, 1.0);
  toy.problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Prior, 3, 3>(
                                   new Prior{Eigen::Vector3d(0.4, -0.6, 1.2)}),
                               nullptr, lone.data());
  toy.eliminated.push_back(lone.data());
  ExpectMatchesDense(toy);
  for (Eigen::Vector3d& c : toy.cameras) toy.problem.SetParameterBlockConstant(c.data());
  SchurNormalEquations normal;
  std::string why;
  ASSERT_TRUE(normal.Init(&toy.problem, toy.eliminated, &why)) << why;
  EXPECT_EQ(normal.reduced_columns(), 0);
  ExpectMatchesDense(toy);
}

TEST(SchurNormalEquationsTest, ByPartsMatchesADenseSolveOfCeresJacobian) {
  Toy toy;
  MakePassesToy(&toy);
  SchurNormalEquations normal;
  std::string why;
  ASSERT_TRUE(normal.Init(&toy.problem, toy.eliminated, &why)) << why;
  EXPECT_EQ(normal.reduced_columns(), 3 + 9 * 3 - 1);
  EXPECT_EQ(normal.reduced_parts(), 3);
  EXPECT_EQ(normal.shared_columns(), 3);
  EXPECT_EQ(normal.largest_part_columns(), 9 + 3);
  ExpectMatchesDense(toy);
}

TEST(SchurNormalEquationsTest, ByPartsGivesTheSameBitsOnOneThreadOrTwo) {
  Toy toy;
  MakePassesToy(&toy);
  Eigen::VectorXd steps[2];
  for (int threads : {1, 2}) {
    SchurNormalEquations normal;
    std::string why;
    ASSERT_TRUE(normal.Init(&toy.problem, toy.eliminated, &why)) << why;
    normal.set_threads(threads);
    double cost = 0.0;
    ASSERT_TRUE(normal.Linearize(&cost));
    const Eigen::VectorXd d = (normal.ScaledDiagonal().array().max(1e-6) / 10.0).matrix();
    ASSERT_TRUE(normal.Solve(d, &steps[threads - 1]));
  }
  EXPECT_EQ(steps[0], steps[1]);
}

TEST(SchurNormalEquationsTest, RefusesAPartOverTheDenseLimit) {
  Toy toy;
  MakePassesToy(&toy);
  SchurNormalEquations normal;
  std::string why;
  EXPECT_FALSE(normal.Init(&toy.problem, toy.eliminated, &why, 11));
  EXPECT_NE(why.find("largest part has 12 columns (of 29 in 3 parts), over the dense "
                     "limit of 11"),
            std::string::npos)
      << why;
  SchurNormalEquations at_limit;
  EXPECT_TRUE(at_limit.Init(&toy.problem, toy.eliminated, &why, 12)) << why;
}

TEST(SchurNormalEquationsTest, SaveRestoreAndPlusMoveOnlyTheFreeComponents) {
  Toy toy;
  MakeToy(&toy);
  SchurNormalEquations normal;
  std::string why;
  ASSERT_TRUE(normal.Init(&toy.problem, toy.eliminated, &why)) << why;
  double cost = 0.0;
  ASSERT_TRUE(normal.Linearize(&cost));
  std::vector<double> x;
  normal.Save(&x);
  const Eigen::VectorXd delta = Eigen::VectorXd::Constant(normal.columns(), 0.01);
  ASSERT_TRUE(normal.Plus(x, delta));
  EXPECT_DOUBLE_EQ(toy.cameras[0].x(), x[0] + 0.01);
  EXPECT_EQ(toy.cameras[1].y(), x[4]);  // held by the manifold
  EXPECT_DOUBLE_EQ(toy.cameras[1].z(), x[5] + 0.01);
  const double height = toy.points[3].z();
  normal.Restore(x);
  ASSERT_TRUE(normal.Plus(x, delta));
  EXPECT_EQ(toy.points[3].z(), height);
  normal.Restore(x);
  std::vector<double> again;
  normal.Save(&again);
  EXPECT_EQ(again, x);
  double restored = 0.0;
  ASSERT_TRUE(normal.Cost(&restored));
  EXPECT_EQ(restored, cost);  // the same order of summation as Linearize
}

TEST(SchurNormalEquationsTest, RefusesAResidualOnTwoEliminatedBlocks) {
  Toy toy;
  MakeToy(&toy);
  toy.problem.AddResidualBlock(
      new ceres::AutoDiffCostFunction<Baseline, 1, 3, 3>(new Baseline), nullptr,
      toy.points[0].data(), toy.points[1].data());
  SchurNormalEquations normal;
  std::string why;
  EXPECT_FALSE(normal.Init(&toy.problem, toy.eliminated, &why));
  EXPECT_NE(why.find("two eliminated blocks"), std::string::npos) << why;
}

TEST(SchurNormalEquationsTest, RefusesBounds) {
  Toy toy;
  MakeToy(&toy);
  toy.problem.SetParameterLowerBound(toy.cameras[2].data(), 0, -10.0);
  SchurNormalEquations normal;
  std::string why;
  EXPECT_FALSE(normal.Init(&toy.problem, toy.eliminated, &why));
  EXPECT_NE(why.find("bounds"), std::string::npos) << why;
}

}  // namespace
}  // namespace boresight
