// The sparse covariance path (LDL^T, one solve per wanted column) against the dense
// eigen-decomposition on the same solved Table 2 problem, and both paths' refusal of an
// information matrix with a direction the data do not see.
#include "ba/estimation/covariance.h"

#include <gtest/gtest.h>

#include <ceres/ceres.h>

#include "ba/calib/calibration_spec.h"
#include "ba/estimation/estimation_problem.h"
#include "tests/calib/calib_test_util.h"

namespace boresight {
namespace {

// r = x0 + 2 x1 - 3: a line, rank 1 in two unknowns.
struct Line {
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = x[0] + 2.0 * x[1] - 3.0;
    return true;
  }
};

TEST(CovarianceTest, SparsePathEqualsDensePath) {
  const auto c = testing::Simulated(testing::Table2(), 12, 0);
  EstimationProblem built;
  std::string error;
  ASSERT_TRUE(BuildProblem(CalibrationSpec(c->data, CeresCalibrationOptions{}), &built, &error))
      << error;
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_SCHUR;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, built.problem(), &summary);
  ASSERT_EQ(summary.termination_type, ceres::CONVERGENCE);
  const std::vector<const double*> blocks = {built.theta(0), built.point(0),
                                             built.attitude(3)};
  CovarianceOptions dense, sparse;
  sparse.max_dense_columns = 0;
  std::vector<Eigen::MatrixXd> a, b;
  ASSERT_TRUE(MarginalCovariances(built.problem(), blocks, dense, &a, &error)) << error;
  ASSERT_TRUE(MarginalCovariances(built.problem(), blocks, sparse, &b, &error)) << error;
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    // Two factorisations of one matrix (condition ~1e5 after scaling): 1e-9 relative.
    EXPECT_LT((a[i] - b[i]).norm(), 1e-9 * a[i].norm()) << "block " << i << "\n"
                                                       << a[i] << "\n" << b[i];
  }
}

TEST(CovarianceTest, BothPathsRefuseADirectionWithoutInformation) {
  ceres::Problem problem;
  double x[2] = {1.0, 2.0}, free_block[1] = {0.0};
  // One residual on x (rank 1 of 2) and a block no residual touches: rank-deficient.
  problem.AddResidualBlock(
      new ceres::AutoDiffCostFunction<Line, 1, 2>(new Line), nullptr, x);
  problem.AddParameterBlock(free_block, 1);
  std::vector<Eigen::MatrixXd> cov;
  std::string error;
  for (int dense_limit : {4000, 0}) {
    CovarianceOptions options;
    options.max_dense_columns = dense_limit;
    EXPECT_FALSE(MarginalCovariances(&problem, {x}, options, &cov, &error));
    EXPECT_NE(error.find("rank-deficient"), std::string::npos) << error;
  }
}

}  // namespace
}  // namespace boresight
