// The Schur-complement marginals against the dense inverse of the whole information
// (MarginalCovariances) on the same solved problems: Table 2 (every marker in every
// image: the dense update path) and a toy network whose points each see two of three
// cameras (the scattered path), with a held coordinate on a point and with no reduced
// system at all; and their refusals: a point block without full information, named (or
// dropped on request), and a residual that couples two eliminated blocks.
#include "ba/estimation/schur_covariance.h"

#include <gtest/gtest.h>

#include <ceres/ceres.h>

#include <algorithm>
#include <random>

#include "ba/calib/calibration_spec.h"
#include "ba/estimation/covariance.h"
#include "ba/estimation/estimation_problem.h"
#include "tests/calib/calib_test_util.h"

namespace boresight {
namespace {

// r = x0 + 2 x1 - 3 on one block; r = x0 - y0 on two; r = y0 - 0.5 on one.
struct Line {
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = x[0] + 2.0 * x[1] - 3.0;
    return true;
  }
};
struct Offset {
  template <typename T>
  bool operator()(const T* y, T* r) const {
    r[0] = y[0] - 0.5;
    return true;
  }
};
struct Difference {
  template <typename T>
  bool operator()(const T* x, const T* y, T* r) const {
    r[0] = x[0] - y[0];
    return true;
  }
};

// The Schur marginals of `input` against MarginalCovariances' dense inverse of the
// whole information, block by block, within `relative`.
void ExpectEqualsDenseInverse(ceres::Problem* problem, const SchurCovarianceInput& input,
                              double relative) {
  SchurCovariances schur;
  std::string error;
  SchurCovarianceInput with_joint = input;
  with_joint.joint = true;
  ASSERT_TRUE(
      SchurMarginalCovariances(problem, with_joint, CovarianceOptions{}, &schur, &error))
      << error;
  std::vector<const double*> blocks = input.wanted;
  blocks.insert(blocks.end(), input.eliminated.begin(), input.eliminated.end());
  std::vector<Eigen::MatrixXd> dense;
  Eigen::MatrixXd dense_joint;
  ASSERT_TRUE(MarginalCovariances(problem, blocks, CovarianceOptions{}, &dense, &error,
                                  &dense_joint))
      << error;
  // The joint covariance of the wanted blocks: the dense inverse's, read across blocks
  // (its diagonal blocks are the marginals exactly: the same matrix), against the
  // Schur complement's.
  Eigen::Index n = 0, at = 0;
  for (const double* b : input.wanted) n += problem->ParameterBlockSize(b);
  ASSERT_EQ(schur.joint.rows(), n);
  for (size_t i = 0; i < dense.size(); ++i) {
    const Eigen::Index size = dense[i].rows();
    EXPECT_EQ(dense_joint.block(at, at, size, size), dense[i]) << "block " << i;
    at += size;
  }
  const Eigen::MatrixXd expected_joint = dense_joint.topLeftCorner(n, n);
  EXPECT_LE((schur.joint - expected_joint).norm(), relative * expected_joint.norm())
      << schur.joint << "\n"
      << expected_joint;
  std::vector<Eigen::MatrixXd> got = schur.wanted;
  got.insert(got.end(), schur.eliminated.begin(), schur.eliminated.end());
  ASSERT_EQ(got.size(), dense.size());
  for (size_t i = 0; i < got.size(); ++i) {
    ASSERT_EQ(got[i].rows(), dense[i].rows());
    EXPECT_LT((got[i] - dense[i]).norm(), relative * dense[i].norm())
        << "block " << i << "\n" << got[i] << "\n" << dense[i];
  }
}

void ExpectSchurEqualsDense(const CeresCalibrationOptions& options) {
  const auto c = testing::Simulated(testing::Table2(), 12, 0);
  EstimationProblem built;
  std::string error;
  ASSERT_TRUE(BuildProblem(CalibrationSpec(c->data, options), &built, &error)) << error;
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_QR;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, built.problem(), &summary);
  ASSERT_EQ(summary.termination_type, ceres::CONVERGENCE);

  SchurCovarianceInput input;
  for (size_t k = 0; k < built.spec().points.size(); ++k)
    if (built.point_used(k) && built.IsFree(built.point(k)))
      input.eliminated.push_back(built.point(k));
  ASSERT_GE(input.eliminated.size(), 2u);
  input.wanted = {built.theta(0), built.attitude(3), built.position(0)};
  // Two factorisations of one matrix whose scaled condition is ~1e5: 1e-8 relative.
  ExpectEqualsDenseInverse(built.problem(), input, 1e-8);
}

TEST(SchurCovarianceTest, EqualsTheDenseInverseOnTable2) {
  ExpectSchurEqualsDense(CeresCalibrationOptions{});
}

TEST(SchurCovarianceTest, EqualsTheDenseInverseWithAHeldAngle) {
  CeresCalibrationOptions options;
  options.held = {Eigen::Vector3i(0, 0, 1)};  // t3 held: a SubsetManifold on theta
  ExpectSchurEqualsDense(options);
}

// r = A x_camera + B x_point - y (2 rows), and a prior r = (x - x0) / sigma (3 rows).
class Linear final : public ceres::SizedCostFunction<2, 3, 3> {
 public:
  explicit Linear(std::mt19937_64* rng) {
    std::normal_distribution<double> n(0.0, 1.0);
    for (int i = 0; i < 6; ++i) a_(i / 3, i % 3) = n(*rng), b_(i / 3, i % 3) = n(*rng);
    y_ = Eigen::Vector2d(n(*rng), n(*rng));
  }
  bool Evaluate(double const* const* x, double* r, double** j) const override {
    const Eigen::Map<const Eigen::Vector3d> camera(x[0]), point(x[1]);
    Eigen::Map<Eigen::Vector2d> residual(r);
    residual = a_ * camera + b_ * point - y_;
    using Row2x3 = Eigen::Matrix<double, 2, 3, Eigen::RowMajor>;
    if (j && j[0]) Eigen::Map<Row2x3>{j[0]} = a_;
    if (j && j[1]) Eigen::Map<Row2x3>{j[1]} = b_;
    return true;
  }

 private:
  Eigen::Matrix<double, 2, 3> a_, b_;
  Eigen::Vector2d y_;
};
class Prior final : public ceres::SizedCostFunction<3, 3> {
 public:
  explicit Prior(double sigma) : sigma_(sigma) {}
  bool Evaluate(double const* const* x, double* r, double** j) const override {
    for (int i = 0; i < 3; ++i) r[i] = x[0][i] / sigma_;
    if (j && j[0])
      Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>{j[0]} =
          Eigen::Matrix3d::Identity() / sigma_;
    return true;
  }

 private:
  double sigma_;
};

// Three cameras with priors and `n_points` points; point k is seen by cameras k % 3 and
// (k + 1) % 3, twice each (4 rows); a point in `once` is seen by one camera, one row pair
// (rank 2 of 3). With cameras_constant the reduced system is empty and each point needs
// its own prior.
struct Network {
  double cameras[3][3] = {};
  double points[8][3] = {};
  ceres::Problem problem;
  Network(int n_points, const std::vector<int>& once, bool cameras_constant) {
    std::mt19937_64 rng(5);
    for (auto& c : cameras) problem.AddResidualBlock(new Prior(0.5), nullptr, c);
    for (int k = 0; k < n_points; ++k) {
      const bool single = std::find(once.begin(), once.end(), k) != once.end();
      for (int v = 0; v < (single ? 1 : 4); ++v)
        problem.AddResidualBlock(new Linear(&rng), nullptr, cameras[(k + v / 2) % 3],
                                 points[k]);
      if (cameras_constant) problem.AddResidualBlock(new Prior(2.0), nullptr, points[k]);
    }
    if (cameras_constant)
      for (auto& c : cameras) problem.SetParameterBlockConstant(c);
  }
};

void ExpectSchurEqualsDenseOn(Network* net, int n_points) {
  SchurCovarianceInput input;
  for (int k = 0; k < n_points; ++k) input.eliminated.push_back(net->points[k]);
  for (auto& c : net->cameras)
    if (!net->problem.IsParameterBlockConstant(c)) input.wanted.push_back(c);
  // A well-conditioned 33-parameter system: two factorisations agree to 1e-10.
  ExpectEqualsDenseInverse(&net->problem, input, 1e-10);
}

TEST(SchurCovarianceTest, EqualsTheDenseInverseWhenPointsSeeSomeCameras) {
  Network net(8, {}, false);
  ExpectSchurEqualsDenseOn(&net, 8);
}

TEST(SchurCovarianceTest, EqualsTheDenseInverseWithAHeldPointCoordinate) {
  Network net(8, {}, false);
  net.problem.SetManifold(net.points[2], new ceres::SubsetManifold(3, {2}));
  ExpectSchurEqualsDenseOn(&net, 8);
}

TEST(SchurCovarianceTest, EqualsTheDenseInverseWithoutAReducedSystem) {
  Network net(8, {}, true);
  ExpectSchurEqualsDenseOn(&net, 8);
}

// Point 7 is seen once (rank 2): on request it is dropped with its rows, and the others'
// covariances equal those of the network without point 7.
TEST(SchurCovarianceTest, DropsAPointWithoutFullInformationAsIfItWereAbsent) {
  Network with(8, {7}, false), without(7, {}, false);
  SchurCovarianceInput input;
  for (int k = 0; k < 8; ++k) input.eliminated.push_back(with.points[k]);
  for (auto& c : with.cameras) input.wanted.push_back(c);
  input.drop_singular = true;
  SchurCovariances got;
  std::string error;
  ASSERT_TRUE(
      SchurMarginalCovariances(&with.problem, input, CovarianceOptions{}, &got, &error))
      << error;
  ASSERT_EQ(got.dropped.size(), 1u);
  EXPECT_EQ(got.dropped[0].first, 7);
  EXPECT_EQ(got.eliminated[7].size(), 0);
  SchurCovarianceInput input7;
  for (int k = 0; k < 7; ++k) input7.eliminated.push_back(without.points[k]);
  for (auto& c : without.cameras) input7.wanted.push_back(c);
  SchurCovariances expected;
  ASSERT_TRUE(SchurMarginalCovariances(&without.problem, input7, CovarianceOptions{},
                                       &expected, &error))
      << error;
  // The same random draws for points 0-6 (point 7's come last): equal up to rounding.
  for (int c = 0; c < 3; ++c)
    EXPECT_LT((got.wanted[c] - expected.wanted[c]).norm(), 1e-12 * expected.wanted[c].norm());
  for (int k = 0; k < 7; ++k)
    EXPECT_LT((got.eliminated[k] - expected.eliminated[k]).norm(),
              1e-12 * expected.eliminated[k].norm());
  input.drop_singular = false;
  EXPECT_FALSE(SchurMarginalCovariances(&with.problem, input, CovarianceOptions{}, &got,
                                        &error));
}

TEST(SchurCovarianceTest, NamesThePointWithoutFullInformation) {
  ceres::Problem problem;
  double x[2] = {1.0, 2.0}, y[1] = {0.5};
  // x is seen along one direction only (rank 1 of 2); y, in the reduced system, is fine.
  problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Line, 1, 2>(new Line), nullptr,
                           x);
  problem.AddResidualBlock(
      new ceres::AutoDiffCostFunction<Offset, 1, 1>(new Offset), nullptr, y);
  SchurCovarianceInput input;
  input.eliminated = {x};
  input.eliminated_names = {"point X"};
  SchurCovariances out;
  std::string error;
  EXPECT_FALSE(SchurMarginalCovariances(&problem, input, CovarianceOptions{}, &out, &error));
  EXPECT_NE(error.find("rank-deficient information of point X"), std::string::npos)
      << error;
}

TEST(SchurCovarianceTest, RefusesAResidualCouplingTwoEliminatedBlocks) {
  ceres::Problem problem;
  double x[1] = {1.0}, y[1] = {0.5};
  problem.AddResidualBlock(
      new ceres::AutoDiffCostFunction<Difference, 1, 1, 1>(new Difference), nullptr,
      x, y);
  SchurCovarianceInput input;
  input.eliminated = {x, y};
  SchurCovariances out;
  std::string error;
  EXPECT_FALSE(SchurMarginalCovariances(&problem, input, CovarianceOptions{}, &out, &error));
  EXPECT_NE(error.find("couples two eliminated blocks"), std::string::npos) << error;
}

// r = A theta + B x_camera + C x_point - y (2 rows): every observation of a campaign
// touches the shared theta.
class Shared final : public ceres::SizedCostFunction<2, 3, 3, 3> {
 public:
  explicit Shared(std::mt19937_64* rng) {
    std::normal_distribution<double> n(0.0, 1.0);
    for (auto* m : {&a_, &b_, &c_})
      for (int i = 0; i < 6; ++i) (*m)(i / 3, i % 3) = n(*rng);
    y_ = Eigen::Vector2d(n(*rng), n(*rng));
  }
  bool Evaluate(double const* const* x, double* r, double** j) const override {
    const Eigen::Map<const Eigen::Vector3d> theta(x[0]), camera(x[1]), point(x[2]);
    Eigen::Map<Eigen::Vector2d>{r} = a_ * theta + b_ * camera + c_ * point - y_;
    using Row2x3 = Eigen::Matrix<double, 2, 3, Eigen::RowMajor>;
    for (int b = 0; b < 3; ++b)
      if (j && j[b]) Eigen::Map<Row2x3>{j[b]} = b == 0 ? a_ : b == 1 ? b_ : c_;
    return true;
  }

 private:
  Eigen::Matrix<double, 2, 3> a_, b_, c_;
  Eigen::Vector2d y_;
};

struct Difference3 {
  template <typename T>
  bool operator()(const T* x, const T* y, T* r) const {
    for (int i = 0; i < 3; ++i) r[i] = x[i] - y[i];
    return true;
  }
};

// A campaign of `passes` passes of three cameras each (with priors) and a theta block
// every observation touches. Pass p's points are seen by two of its cameras (the
// scattered path), and its last point by all three (every column of its part: the
// batched path). With `linked`, a relative prior couples pass 0's first two cameras
// (a residual on reduced blocks only) and pass 1's camera 2 to pass 2's camera 0 (so
// passes 1 and 2 are one part).
struct Campaign {
  static constexpr int kPoints = 5;  // per pass
  double theta[3] = {};
  double cameras[4][3][3] = {};
  double points[4][kPoints][3] = {};
  ceres::Problem problem;
  Campaign(int passes, bool linked) {
    std::mt19937_64 rng(11);
    problem.AddResidualBlock(new Prior(1.0), nullptr, theta);
    for (int p = 0; p < passes; ++p) {
      for (auto& c : cameras[p]) problem.AddResidualBlock(new Prior(0.5), nullptr, c);
      for (int k = 0; k < kPoints; ++k) {
        const int seen = k == kPoints - 1 ? 3 : 2;
        for (int v = 0; v < 2 * seen; ++v)
          problem.AddResidualBlock(new Shared(&rng), nullptr, theta,
                                   cameras[p][(k + v / 2) % 3], points[p][k]);
      }
    }
    if (linked) {
      using Link = ceres::AutoDiffCostFunction<Difference3, 3, 3, 3>;
      problem.AddResidualBlock(new Link(new Difference3), nullptr, cameras[0][0],
                               cameras[0][1]);
      problem.AddResidualBlock(new Link(new Difference3), nullptr, cameras[1][2],
                               cameras[2][0]);
    }
  }
  SchurCovarianceInput Input(int passes) {
    SchurCovarianceInput input;
    for (int p = 0; p < passes; ++p)
      for (auto& x : points[p]) input.eliminated.push_back(x);
    // theta and one camera of every pass: their joint covariance crosses the parts.
    input.wanted.push_back(theta);
    for (int p = 0; p < passes; ++p) input.wanted.push_back(cameras[p][1]);
    return input;
  }
};

TEST(SchurCovarianceTest, HoldsACampaignInPartsAndEqualsTheDenseInverse) {
  Campaign net(4, false);
  SchurCovariances parts;
  std::string error;
  ASSERT_TRUE(SchurMarginalCovariances(&net.problem, net.Input(4), CovarianceOptions{},
                                       &parts, &error))
      << error;
  EXPECT_EQ(parts.reduced_columns, 3 + 4 * 9);
  EXPECT_EQ(parts.reduced_parts, 4);   // one a pass
  EXPECT_EQ(parts.reduced_shared, 3);  // theta, touched by every point
  EXPECT_EQ(parts.largest_part, 9 + 3);
  // A well-conditioned 39-parameter system: the parts and one dense inverse agree to
  // 1e-10 (marginals of theta, of a camera of each pass across passes, of every point).
  ExpectEqualsDenseInverse(&net.problem, net.Input(4), 1e-10);
}

TEST(SchurCovarianceTest, JoinsPartsCoupledByAResidualOnTheReducedBlocks) {
  Campaign net(4, true);
  SchurCovariances parts;
  std::string error;
  ASSERT_TRUE(SchurMarginalCovariances(&net.problem, net.Input(4), CovarianceOptions{},
                                       &parts, &error))
      << error;
  EXPECT_EQ(parts.reduced_parts, 3);  // passes 1 and 2 are joined by their residual
  EXPECT_EQ(parts.largest_part, 18 + 3);
  ExpectEqualsDenseInverse(&net.problem, net.Input(4), 1e-10);
}

TEST(SchurCovarianceTest, OnePassIsOneDensePart) {
  Campaign net(1, false);
  SchurCovariances parts;
  std::string error;
  ASSERT_TRUE(SchurMarginalCovariances(&net.problem, net.Input(1), CovarianceOptions{},
                                       &parts, &error))
      << error;
  EXPECT_EQ(parts.reduced_parts, 1);
  EXPECT_EQ(parts.reduced_shared, 0);
  EXPECT_EQ(parts.largest_part, 12);
  ExpectEqualsDenseInverse(&net.problem, net.Input(1), 1e-10);
}

TEST(SchurCovarianceTest, NamesTheLargestPartOverTheDenseLimit) {
  Campaign net(4, false);
  CovarianceOptions options;
  options.max_dense_columns = 11;  // the parts have 12 columns, the system 39
  SchurCovariances parts;
  std::string error;
  EXPECT_FALSE(
      SchurMarginalCovariances(&net.problem, net.Input(4), options, &parts, &error));
  EXPECT_NE(error.find("the reduced system has 39 columns, its largest part 12 (dense "
                       "limit 11)"),
            std::string::npos)
      << error;
}

// A fourth camera in pass 3, seen by one pair of rows only (rank 2 of its 3 columns),
// with a point that pass 3's camera 0 also sees: pass 3's part is rank-deficient, and
// the message names its size.
TEST(SchurCovarianceTest, NamesARankDeficientPart) {
  Campaign net(4, false);
  double lonely[3] = {}, point[3] = {};
  std::mt19937_64 rng(3);
  net.problem.AddResidualBlock(new Linear(&rng), nullptr, lonely, point);
  for (int v = 0; v < 2; ++v)
    net.problem.AddResidualBlock(new Linear(&rng), nullptr, net.cameras[3][0], point);
  SchurCovarianceInput input = net.Input(4);
  input.eliminated.push_back(point);
  SchurCovariances parts;
  std::string error;
  EXPECT_FALSE(
      SchurMarginalCovariances(&net.problem, input, CovarianceOptions{}, &parts, &error));
  EXPECT_NE(error.find("rank-deficient reduced system of a part of 15 of its 42 "
                       "parameters"),
            std::string::npos)
      << error;
}

}  // namespace
}  // namespace boresight
