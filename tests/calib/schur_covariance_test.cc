// The Schur-complement marginals against the dense inverse of the whole information
// (MarginalCovariances) on the same solved problems, and their refusals: a point block
// without full information, named, and a residual that couples two eliminated blocks.
#include "ba/calib/schur_covariance.h"

#include <gtest/gtest.h>

#include <ceres/ceres.h>

#include "ba/calib/calibration_problem.h"
#include "calib_test_util.h"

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

void ExpectSchurEqualsDense(const CeresCalibrationOptions& options) {
  const auto c = testing::Simulated(testing::Table2(), 12, 0);
  CalibrationProblem built;
  std::string error;
  ASSERT_TRUE(BuildCalibrationProblem(c->data, options, &built, &error)) << error;
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_QR;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, built.problem.get(), &summary);
  ASSERT_EQ(summary.termination_type, ceres::CONVERGENCE);

  SchurCovarianceInput input;
  for (const auto& p : built.params.point)
    if (!built.problem->IsParameterBlockConstant(const_cast<double*>(p.data())))
      input.eliminated.push_back(p.data());
  ASSERT_GE(input.eliminated.size(), 2u);
  input.wanted = {built.params.theta[0].data(), built.params.attitude[3].data(),
                  built.params.position[0].data()};
  SchurCovariances schur;
  ASSERT_TRUE(SchurMarginalCovariances(built.problem.get(), input, CovarianceOptions{},
                                       &schur, &error))
      << error;
  std::vector<const double*> blocks = input.wanted;
  blocks.insert(blocks.end(), input.eliminated.begin(), input.eliminated.end());
  std::vector<Eigen::MatrixXd> dense;
  ASSERT_TRUE(MarginalCovariances(built.problem.get(), blocks, CovarianceOptions{}, &dense,
                                  &error))
      << error;
  std::vector<Eigen::MatrixXd> got = schur.wanted;
  got.insert(got.end(), schur.eliminated.begin(), schur.eliminated.end());
  ASSERT_EQ(got.size(), dense.size());
  for (size_t i = 0; i < got.size(); ++i) {
    // Two factorisations of one matrix whose scaled condition is ~1e5: 1e-8 relative.
    ASSERT_EQ(got[i].rows(), dense[i].rows());
    EXPECT_LT((got[i] - dense[i]).norm(), 1e-8 * dense[i].norm())
        << "block " << i << "\n" << got[i] << "\n" << dense[i];
  }
}

TEST(SchurCovarianceTest, EqualsTheDenseInverseOnTable2) {
  ExpectSchurEqualsDense(CeresCalibrationOptions{});
}

TEST(SchurCovarianceTest, EqualsTheDenseInverseWithAHeldAngle) {
  CeresCalibrationOptions options;
  options.held = {Eigen::Vector3i(0, 0, 1)};  // t3 held: a SubsetManifold on theta
  ExpectSchurEqualsDense(options);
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

}  // namespace
}  // namespace boresight
