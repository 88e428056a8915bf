// Covariance of chosen parameter blocks of a solved Ceres problem, from the Gauss-Newton
// information J^T J at the solution (loss functions applied). Columns are Jacobi-scaled
// before factorising, so a problem mixing radians (information 1e12) and metres
// (information 1) is judged by its geometry, not its units; a rank deficiency is
// reported with its figure instead of printing numbers.
#ifndef BORESIGHT_BA_CALIB_COVARIANCE_H_
#define BORESIGHT_BA_CALIB_COVARIANCE_H_

#include <string>
#include <vector>

#include <ceres/problem.h>
#include <Eigen/Core>

namespace boresight {

struct CovarianceOptions {
  // Scaled information with eigenvalue ratio above this is rank-deficient (dense path:
  // exact eigenvalues; sparse path: the ratio of the LDL^T pivots, a close proxy).
  double max_condition = 1e12;
  // Up to this many free parameters the information is inverted densely (O(n^3), and
  // any block's covariance is available); above it, a sparse LDL^T (AMD ordering)
  // solves only for the requested blocks' columns, so a million-observation adjustment
  // still gets the covariance of its angles.
  int max_dense_columns = 4000;
  // The sparse path's cost is one solve per requested column: above this many it
  // refuses (with the figure) rather than run for an hour. A Schur-complement marginal
  // (points eliminated once) is the way to many point covariances at scale.
  int max_sparse_wanted_columns = 200;
};

// A tangent-space covariance of block b mapped back through its manifold (a selection
// matrix for SubsetManifold: held coordinates get zero rows and columns).
Eigen::MatrixXd TangentToAmbientCovariance(ceres::Problem* problem, const double* b,
                                           const Eigen::MatrixXd& tangent_cov);

// The marginal covariance of each block in `blocks` (tangent space of each block; a
// held angle of a SubsetManifold block gets a zero row and column). All non-constant
// blocks of the problem are marginalised. Returns false with *error when the
// information is singular or too ill-conditioned.
bool MarginalCovariances(ceres::Problem* problem, const std::vector<const double*>& blocks,
                         const CovarianceOptions& options,
                         std::vector<Eigen::MatrixXd>* covariances, std::string* error);

}  // namespace boresight

#endif  // BORESIGHT_BA_CALIB_COVARIANCE_H_
