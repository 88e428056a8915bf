// The wanted blocks' marginal is the inverse of their Schur complement, i.e. their
// blocks of the full inverse information. Small problems: an eigen-decomposition of the
// dense information (which also yields the condition number that decides
// "rank-deficient"). Large ones: a sparse LDL^T and one solve per wanted column.
#include "ba/estimation/covariance.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdio>
#include <map>

#include <ceres/ceres.h>
#include <ceres/crs_matrix.h>
#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "ba/estimation/schur_covariance.h"

namespace boresight {

Eigen::MatrixXd TangentToAmbientCovariance(ceres::Problem* problem, const double* b,
                                           const Eigen::MatrixXd& tangent_cov) {
  if (tangent_cov.rows() == problem->ParameterBlockSize(b)) return tangent_cov;
  const Eigen::MatrixXd plus = AmbientFromTangent(problem, b);
  return plus * tangent_cov * plus.transpose();
}

Eigen::MatrixXd AmbientFromTangent(ceres::Problem* problem, const double* b) {
  const int ambient = problem->ParameterBlockSize(b);
  const int tangent = problem->ParameterBlockTangentSize(b);
  if (tangent == ambient) return Eigen::MatrixXd::Identity(ambient, ambient);
  const ceres::Manifold* manifold = problem->GetManifold(const_cast<double*>(b));
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> plus(ambient,
                                                                              tangent);
  manifold->PlusJacobian(b, plus.data());
  return plus;
}

Eigen::MatrixXd JointAmbientCovariance(
    ceres::Problem* problem, const std::vector<const double*>& blocks,
    const std::function<bool(const double*, const double*, Eigen::MatrixXd*)>&
        tangent_block) {
  int n = 0;
  for (const double* b : blocks) n += problem->ParameterBlockSize(b);
  Eigen::MatrixXd joint = Eigen::MatrixXd::Zero(n, n);
  int row = 0;
  for (const double* a : blocks) {
    const int na = problem->ParameterBlockSize(a);
    int col = 0;
    for (const double* b : blocks) {
      const int nb = problem->ParameterBlockSize(b);
      Eigen::MatrixXd c;
      if (tangent_block(a, b, &c))
        joint.block(row, col, na, nb) = AmbientFromTangent(problem, a) * c *
                                        AmbientFromTangent(problem, b).transpose();
      col += nb;
    }
    row += na;
  }
  return joint;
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

bool InvertInformation(const Eigen::MatrixXd& h, const CovarianceOptions& options,
                       Eigen::MatrixXd* inverse, std::string* error) {
  const int columns = static_cast<int>(h.rows());
  if (columns == 0) {  // nothing free: nothing to invert
    inverse->resize(0, 0);
    return true;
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
  *inverse = scale.asDiagonal() * inv_scaled * scale.asDiagonal();
  return true;
}

namespace {

// J^T J of a CRS Jacobian, dense.
Eigen::MatrixXd Gram(const ceres::CRSMatrix& jacobian) {
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(jacobian.num_cols, jacobian.num_cols);
  for (int r = 0; r < jacobian.num_rows; ++r) {
    for (int i = jacobian.rows[r]; i < jacobian.rows[r + 1]; ++i) {
      for (int k = jacobian.rows[r]; k < jacobian.rows[r + 1]; ++k) {
        h(jacobian.cols[i], jacobian.cols[k]) += jacobian.values[i] * jacobian.values[k];
      }
    }
  }
  return h;
}

}  // namespace

bool DenseInformation(ceres::Problem* problem,
                      const std::vector<ceres::ResidualBlockId>& residual_blocks,
                      Eigen::MatrixXd* information,
                      std::vector<std::pair<const double*, int>>* first_column,
                      std::string* error) {
  std::vector<double*> all;
  problem->GetParameterBlocks(&all);
  ceres::Problem::EvaluateOptions eval;
  eval.residual_blocks = residual_blocks;
  first_column->clear();
  int columns = 0;
  for (double* b : all) {
    if (problem->IsParameterBlockConstant(b)) continue;
    eval.parameter_blocks.push_back(b);
    first_column->push_back({b, columns});
    columns += problem->ParameterBlockTangentSize(b);
  }
  if (first_column->empty()) {  // Ceres would read an empty list as every block
    information->resize(0, 0);
    return true;
  }
  ceres::CRSMatrix jacobian;
  if (!problem->Evaluate(eval, nullptr, nullptr, nullptr, &jacobian)) {
    *error = "covariance: the problem cannot be evaluated here";
    return false;
  }
  *information = Gram(jacobian);
  return true;
}

bool MarginalCovariances(ceres::Problem* problem,
                         const std::vector<const double*>& blocks,
                         const CovarianceOptions& options,
                         std::vector<Eigen::MatrixXd>* covariances, std::string* error,
                         Eigen::MatrixXd* joint) {
  if (joint) joint->resize(0, 0);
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
  if (columns == 0) {
    // Ceres reads an empty block list as "every block": every requested block is
    // constant, and its covariance is zero.
    covariances->clear();
    for (const double* b : blocks) {
      const int ambient = problem->ParameterBlockSize(b);
      covariances->push_back(Eigen::MatrixXd::Zero(ambient, ambient));
    }
    return true;
  }
  ceres::CRSMatrix jacobian;
  if (!problem->Evaluate(eval, nullptr, nullptr, nullptr, &jacobian)) {
    *error = "covariance: the problem cannot be evaluated at the solution";
    return false;
  }
  if (columns > options.max_dense_columns)
    return SparseMarginals(problem, blocks, column_of, jacobian, options, covariances, error);
  Eigen::MatrixXd inv;
  if (!InvertInformation(Gram(jacobian), options, &inv, error)) return false;
  covariances->clear();
  for (const double* b : blocks) {
    const int ambient = problem->ParameterBlockSize(b);
    auto it = column_of.find(b);
    if (it == column_of.end()) {
      covariances->push_back(Eigen::MatrixXd::Zero(ambient, ambient));  // constant block
      continue;
    }
    const auto [first, tangent] = it->second;
    covariances->push_back(
        TangentToAmbientCovariance(problem, b, inv.block(first, first, tangent, tangent)));
  }
  if (joint) {
    // The same inverse, read across blocks (a constant block: zero rows and columns).
    *joint = JointAmbientCovariance(
        problem, blocks, [&](const double* a, const double* b, Eigen::MatrixXd* c) {
          const auto ia = column_of.find(a), ib = column_of.find(b);
          if (ia == column_of.end() || ib == column_of.end()) return false;
          *c = inv.block(ia->second.first, ib->second.first, ia->second.second,
                         ib->second.second);
          return true;
        });
  }
  return true;
}

const char* CovarianceMethodName(CovarianceMethod method) {
  switch (method) {
    case CovarianceMethod::kAuto: return "auto";
    case CovarianceMethod::kDense: return "dense";
    case CovarianceMethod::kSparse: return "sparse";
    case CovarianceMethod::kSchur: return "schur";
  }
  return "?";
}

bool ComputeCovariances(ceres::Problem* problem, const CovarianceRequest& request,
                        const CovarianceOptions& options, CovarianceResult* result,
                        std::string* error) {
  *result = CovarianceResult{};
  std::vector<double*> blocks;
  problem->GetParameterBlocks(&blocks);
  if (std::all_of(blocks.begin(), blocks.end(),
                  [&](double* b) { return problem->IsParameterBlockConstant(b); })) {
    // Nothing is estimated: every requested block is known exactly.
    auto zeros = [&](const std::vector<const double*>& blocks,
                     std::vector<Eigen::MatrixXd>* out) {
      for (const double* b : blocks) {
        const int ambient = problem->ParameterBlockSize(b);
        out->push_back(Eigen::MatrixXd::Zero(ambient, ambient));
      }
    };
    zeros(request.blocks, &result->blocks);
    zeros(request.eliminated, &result->eliminated);
    int n = 0;
    for (const double* b : request.blocks) n += problem->ParameterBlockSize(b);
    if (request.joint) result->joint = Eigen::MatrixXd::Zero(n, n);
    result->method = request.method;
    return true;
  }
  CovarianceMethod method = request.method;
  if (method == CovarianceMethod::kAuto && !request.eliminated.empty())
    method = CovarianceMethod::kSchur;
  if (method == CovarianceMethod::kSchur) {
    SchurCovarianceInput input;
    input.eliminated = request.eliminated;
    input.eliminated_names = request.eliminated_names;
    input.wanted = request.blocks;
    input.drop_singular = request.drop_singular;
    input.joint = request.joint;
    SchurCovariances schur;
    std::string why;
    if (SchurMarginalCovariances(problem, input, options, &schur, &why)) {
      result->method = CovarianceMethod::kSchur;
      result->blocks = std::move(schur.wanted);
      result->joint = std::move(schur.joint);
      result->eliminated = std::move(schur.eliminated);
      result->dropped = std::move(schur.dropped);
      result->reduced_parts = schur.reduced_parts;
      result->reduced_shared = schur.reduced_shared;
      return true;
    }
    if (request.method == CovarianceMethod::kSchur) {
      *error = why;
      return false;
    }
    // The dense or sparse method serves a few columns of any size of problem.
    result->eliminated_failure = why;
    result->method = CovarianceMethod::kAuto;  // dense or sparse, by size
    return MarginalCovariances(problem, request.blocks, options, &result->blocks, error,
                               request.joint ? &result->joint : nullptr);
  }
  CovarianceOptions forced = options;
  if (method == CovarianceMethod::kDense) forced.max_dense_columns = INT_MAX;
  if (method == CovarianceMethod::kSparse) forced.max_dense_columns = -1;
  std::vector<const double*> all = request.blocks;
  all.insert(all.end(), request.eliminated.begin(), request.eliminated.end());
  std::vector<Eigen::MatrixXd> covariances;
  Eigen::MatrixXd joint;
  if (!MarginalCovariances(problem, all, forced, &covariances, error,
                           request.joint ? &joint : nullptr))
    return false;
  if (joint.size() > 0) {
    int n = 0;
    for (const double* b : request.blocks) n += problem->ParameterBlockSize(b);
    result->joint = joint.topLeftCorner(n, n);
  }
  result->method = method;
  result->blocks.assign(covariances.begin(), covariances.begin() + request.blocks.size());
  result->eliminated.assign(covariances.begin() + request.blocks.size(), covariances.end());
  return true;
}

}  // namespace boresight
