// Marginal covariances of a bundle-adjustment problem through the Schur complement: the
// point blocks (each residual touches at most one of them) are eliminated once, the
// reduced system S of everything else is factorised once, and each point's marginal is
// its own 3x3 back-substitution,
//   C_ff = S^-1,   C_kk = W_k^-1 + W_k^-1 B_k^T S^-1 B_k W_k^-1,
// with W_k the point's own information and B_k its coupling to the rest. S is held by
// parts (partitioned_reduced_system.h): one dense part when the points tie every image
// to every other, else one part per group of images that share points (the passes of a
// campaign) plus the columns every point touches. A point's marginal then costs
// O(m_k^2) for its m_k touched columns, and S^-1 O(sum over parts of (n_c + n_s)^3):
// neither grows with points x reduced columns, so every object of a million-observation
// adjustment, or of a 2,000-image campaign, gets its covariance (MarginalCovariances
// refuses more than a few hundred columns at that size).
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
  // The parts it was held and inverted in (partitioned_reduced_system.h): 1 for the
  // whole system; with more, the columns every part shares and the largest part's size.
  int reduced_parts = 0;
  int reduced_shared = 0;
  int largest_part = 0;
  double reduced_condition = 0.0;           // estimated (L1) condition of scaled S
};

// Jacobi-scaled like MarginalCovariances (options.max_condition applies to every point's
// scaled W_k, exactly, and to the scaled S, as the estimate 1 / rcond of its Cholesky
// factor, the largest over the parts); options.max_dense_columns bounds the largest part
// (with the shared columns), which is held densely.
// Returns false with *error naming the block, or the reduced system, that is
// rank-deficient.
bool SchurMarginalCovariances(ceres::Problem* problem, const SchurCovarianceInput& input,
                              const CovarianceOptions& options, SchurCovariances* out,
                              std::string* error);

}  // namespace boresight

#endif  // BORESIGHT_BA_ESTIMATION_SCHUR_COVARIANCE_H_
