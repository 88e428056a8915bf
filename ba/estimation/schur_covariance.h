// Marginal covariances of a bundle-adjustment problem through the Schur complement: the
// point blocks (each residual touches at most one of them) are eliminated once, the
// reduced system S of everything else is factorised once, and each point's marginal is
// its own 3x3 back-substitution,
//   C_ff = S^-1,   C_kk = W_k^-1 + W_k^-1 B_k^T S^-1 B_k W_k^-1,
// with W_k the point's own information and B_k its coupling to the rest. This costs
// O(points x reduced^2) instead of one sparse solve per wanted column, so every object
// of a million-observation adjustment gets its covariance (MarginalCovariances refuses
// more than a few hundred columns at that size).
#ifndef BORESIGHT_BA_ESTIMATION_SCHUR_COVARIANCE_H_
#define BORESIGHT_BA_ESTIMATION_SCHUR_COVARIANCE_H_

#include <string>
#include <vector>

#include <ceres/problem.h>
#include <Eigen/Core>

#include "ba/estimation/covariance.h"

namespace boresight {

struct SchurCovarianceInput {
  // Non-constant blocks to eliminate; each residual may touch at most one of them and
  // none may exceed 6 tangent parameters.
  std::vector<const double*> eliminated;
  // Names of the eliminated blocks for messages ("point M2"); empty: "block #k".
  std::vector<std::string> eliminated_names;
  // Blocks of the reduced system whose covariance is wanted (constant ones get zeros).
  std::vector<const double*> wanted;
  // An eliminated block whose own information W_k is rank-deficient (a point seen along
  // one line only, without a height prior): false, the whole call fails; true, the block
  // is dropped with its rows (the rest is then conditioned on fewer observations, never
  // on a point taken as known) and listed in SchurCovariances::dropped.
  bool drop_singular = false;
  bool joint = false;  // also SchurCovariances::joint (CovarianceRequest::joint)
};

struct SchurCovariances {
  std::vector<Eigen::MatrixXd> wanted;      // ambient space, in SchurCovarianceInput order
  Eigen::MatrixXd joint;  // of all wanted blocks (input.joint), ambient, in input order
  std::vector<Eigen::MatrixXd> eliminated;  // ambient space, in input order; 0x0 if dropped
  std::vector<std::pair<int, double>> dropped;  // eliminated index, condition of its W_k
  int reduced_columns = 0;                  // tangent size of the reduced system
  double reduced_condition = 0.0;           // estimated (L1) condition of scaled S
};

// Jacobi-scaled like MarginalCovariances (options.max_condition applies to every point's
// scaled W_k, exactly, and to the scaled S, as the estimate 1 / rcond of its Cholesky
// factor); options.max_dense_columns bounds the reduced system, which is held densely.
// Returns false with *error naming the block, or the reduced system, that is
// rank-deficient.
bool SchurMarginalCovariances(ceres::Problem* problem, const SchurCovarianceInput& input,
                              const CovarianceOptions& options, SchurCovariances* out,
                              std::string* error);

}  // namespace boresight

#endif  // BORESIGHT_BA_ESTIMATION_SCHUR_COVARIANCE_H_
