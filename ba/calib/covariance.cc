// Dense information for now: small calibration problems have at most a few hundred free
// parameters. The wanted blocks' marginal is the inverse of the Schur complement, here
// simply the corresponding blocks of the full inverse through an eigen-decomposition
// (which also yields the condition number that decides "rank-deficient").
#include "ba/calib/covariance.h"

#include <cstdio>
#include <map>

#include <ceres/ceres.h>
#include <ceres/crs_matrix.h>
#include <Eigen/Dense>

namespace boresight {

bool MarginalCovariances(ceres::Problem* problem, const std::vector<const double*>& blocks,
                         const CovarianceOptions& options,
                         std::vector<Eigen::MatrixXd>* covariances, std::string* error) {
  std::vector<double*> all;
  problem->GetParameterBlocks(&all);
  ceres::Problem::EvaluateOptions eval;
  std::map<const double*, std::pair<int, int>> column_of;  // block -> (first, tangent size)
  int columns = 0;
  for (double* b : all) {
    if (problem->IsParameterBlockConstant(b)) continue;
    eval.parameter_blocks.push_back(b);
    const int size = problem->ParameterBlockTangentSize(b);
    column_of[b] = {columns, size};
    columns += size;
  }
  // The dense path is O(n^3): beyond this many free parameters say so rather than stall.
  constexpr int kMaxDenseColumns = 4000;
  if (columns > kMaxDenseColumns) {
    *error = "covariance: not computed, " + std::to_string(columns) +
             " free parameters exceed the dense limit of " +
             std::to_string(kMaxDenseColumns);
    return false;
  }
  ceres::CRSMatrix jacobian;
  if (!problem->Evaluate(eval, nullptr, nullptr, nullptr, &jacobian)) {
    *error = "covariance: the problem cannot be evaluated at the solution";
    return false;
  }
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(columns, columns);
  for (int r = 0; r < jacobian.num_rows; ++r) {
    for (int i = jacobian.rows[r]; i < jacobian.rows[r + 1]; ++i) {
      for (int k = jacobian.rows[r]; k < jacobian.rows[r + 1]; ++k) {
        h(jacobian.cols[i], jacobian.cols[k]) += jacobian.values[i] * jacobian.values[k];
      }
    }
  }
  Eigen::VectorXd scale(columns);
  for (int i = 0; i < columns; ++i) {
    if (!(h(i, i) > 0.0)) {
      *error = "covariance: rank-deficient (a parameter has no information at all)";
      return false;
    }
    scale[i] = 1.0 / std::sqrt(h(i, i));
  }
  const Eigen::MatrixXd hs = scale.asDiagonal() * h * scale.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(hs);
  const double lo = eig.eigenvalues()[0], hi = eig.eigenvalues()[columns - 1];
  if (!(lo > 0.0) || hi / lo > options.max_condition) {
    char buf[160];
    std::snprintf(buf, sizeof(buf),
                  "covariance: rank-deficient information (condition number %.3g after "
                  "scaling, limit %.3g)",
                  lo > 0.0 ? hi / lo : INFINITY, options.max_condition);
    *error = buf;
    return false;
  }
  const Eigen::MatrixXd inv_scaled = eig.eigenvectors() *
                                     eig.eigenvalues().cwiseInverse().asDiagonal() *
                                     eig.eigenvectors().transpose();
  const Eigen::MatrixXd inv = scale.asDiagonal() * inv_scaled * scale.asDiagonal();
  covariances->clear();
  for (const double* b : blocks) {
    const int ambient = problem->ParameterBlockSize(b);
    auto it = column_of.find(b);
    if (it == column_of.end()) {
      covariances->push_back(Eigen::MatrixXd::Zero(ambient, ambient));  // constant block
      continue;
    }
    const auto [first, tangent] = it->second;
    Eigen::MatrixXd tangent_cov = inv.block(first, first, tangent, tangent);
    if (tangent == ambient) {
      covariances->push_back(tangent_cov);
      continue;
    }
    // Map the tangent covariance back through the manifold's PlusJacobian (a selection
    // matrix for SubsetManifold: held coordinates get zeros).
    const ceres::Manifold* manifold = problem->GetManifold(const_cast<double*>(b));
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> plus(ambient,
                                                                               tangent);
    manifold->PlusJacobian(b, plus.data());
    covariances->push_back(plus * tangent_cov * plus.transpose());
  }
  return true;
}

}  // namespace boresight
