// The wanted blocks' marginal is the inverse of their Schur complement, i.e. their
// blocks of the full inverse information. Small problems: an eigen-decomposition of the
// dense information (which also yields the condition number that decides
// "rank-deficient"). Large ones: a sparse LDL^T and one solve per wanted column.
#include "ba/calib/covariance.h"

#include <cstdio>
#include <map>

#include <ceres/ceres.h>
#include <ceres/crs_matrix.h>
#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

namespace boresight {

Eigen::MatrixXd TangentToAmbientCovariance(ceres::Problem* problem, const double* b,
                                           const Eigen::MatrixXd& tangent_cov) {
  const int ambient = problem->ParameterBlockSize(b);
  const int tangent = static_cast<int>(tangent_cov.rows());
  if (tangent == ambient) return tangent_cov;
  const ceres::Manifold* manifold = problem->GetManifold(const_cast<double*>(b));
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> plus(ambient,
                                                                             tangent);
  manifold->PlusJacobian(b, plus.data());
  return plus * tangent_cov * plus.transpose();
}

namespace {

using ColumnMap = std::map<const double*, std::pair<int, int>>;

bool SparseMarginals(ceres::Problem* problem, const std::vector<const double*>& blocks,
                     const ColumnMap& column_of, const ceres::CRSMatrix& jacobian,
                     const CovarianceOptions& options,
                     std::vector<Eigen::MatrixXd>* covariances, std::string* error) {
  using Sparse = Eigen::SparseMatrix<double>;
  const int n = jacobian.num_cols;
  int wanted_columns = 0;
  for (const double* b : blocks) {
    auto it = column_of.find(b);
    if (it != column_of.end()) wanted_columns += it->second.second;
  }
  if (wanted_columns > options.max_sparse_wanted_columns) {
    *error = "covariance: not computed for " + std::to_string(wanted_columns) +
             " requested columns of a " + std::to_string(n) +
             "-parameter problem (sparse limit " +
             std::to_string(options.max_sparse_wanted_columns) + ")";
    return false;
  }
  const Eigen::Map<const Eigen::SparseMatrix<double, Eigen::RowMajor>> j(
      jacobian.num_rows, n, static_cast<int>(jacobian.values.size()), jacobian.rows.data(),
      jacobian.cols.data(), jacobian.values.data());
  Sparse h = Sparse(j.transpose()) * Sparse(j);
  Eigen::VectorXd scale(n);
  for (int i = 0; i < n; ++i) {
    const double d = h.coeff(i, i);
    if (!(d > 0.0)) {
      *error = "covariance: rank-deficient (a parameter has no information at all)";
      return false;
    }
    scale[i] = 1.0 / std::sqrt(d);
  }
  h = scale.asDiagonal() * h * scale.asDiagonal();
  Eigen::SimplicialLDLT<Sparse> ldlt(h);
  if (ldlt.info() != Eigen::Success) {
    *error = "covariance: rank-deficient information (sparse LDL^T failed)";
    return false;
  }
  const Eigen::VectorXd d = ldlt.vectorD();
  const double lo = d.minCoeff(), hi = d.maxCoeff();
  if (!(lo > 0.0) || hi / lo > options.max_condition) {
    char buf[160];
    std::snprintf(buf, sizeof(buf),
                  "covariance: rank-deficient information (LDL^T pivot ratio %.3g after "
                  "scaling, limit %.3g)",
                  lo > 0.0 ? hi / lo : INFINITY, options.max_condition);
    *error = buf;
    return false;
  }
  covariances->clear();
  for (const double* b : blocks) {
    auto it = column_of.find(b);
    if (it == column_of.end()) {
      const int ambient = problem->ParameterBlockSize(b);
      covariances->push_back(Eigen::MatrixXd::Zero(ambient, ambient));
      continue;
    }
    const auto [first, tangent] = it->second;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, tangent);
    for (int k = 0; k < tangent; ++k) rhs(first + k, k) = 1.0;
    const Eigen::MatrixXd x = ldlt.solve(rhs);
    Eigen::MatrixXd cov = x.middleRows(first, tangent);
    cov = scale.segment(first, tangent).asDiagonal() * cov *
          scale.segment(first, tangent).asDiagonal();
    covariances->push_back(TangentToAmbientCovariance(problem, b, 0.5 * (cov + cov.transpose())));
  }
  return true;
}

}  // namespace

bool MarginalCovariances(ceres::Problem* problem, const std::vector<const double*>& blocks,
                         const CovarianceOptions& options,
                         std::vector<Eigen::MatrixXd>* covariances, std::string* error) {
  std::vector<double*> all;
  problem->GetParameterBlocks(&all);
  ceres::Problem::EvaluateOptions eval;
  ColumnMap column_of;  // block -> (first column, tangent size)
  int columns = 0;
  for (double* b : all) {
    if (problem->IsParameterBlockConstant(b)) continue;
    eval.parameter_blocks.push_back(b);
    const int size = problem->ParameterBlockTangentSize(b);
    column_of[b] = {columns, size};
    columns += size;
  }
  ceres::CRSMatrix jacobian;
  if (!problem->Evaluate(eval, nullptr, nullptr, nullptr, &jacobian)) {
    *error = "covariance: the problem cannot be evaluated at the solution";
    return false;
  }
  if (columns > options.max_dense_columns)
    return SparseMarginals(problem, blocks, column_of, jacobian, options, covariances, error);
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
    covariances->push_back(TangentToAmbientCovariance(problem, b, inv.block(first, first, tangent, tangent)));
  }
  return true;
}

}  // namespace boresight
