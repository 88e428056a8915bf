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
  // Scaled information with eigenvalue ratio above this is rank-deficient.
  double max_condition = 1e12;
};

// The marginal covariance of each block in `blocks` (tangent space of each block; a
// held angle of a SubsetManifold block gets a zero row and column). All non-constant
// blocks of the problem are marginalised. Returns false with *error when the
// information is singular or too ill-conditioned.
bool MarginalCovariances(ceres::Problem* problem, const std::vector<const double*>& blocks,
                         const CovarianceOptions& options,
                         std::vector<Eigen::MatrixXd>* covariances, std::string* error);

}  // namespace boresight

#endif  // BORESIGHT_BA_CALIB_COVARIANCE_H_
