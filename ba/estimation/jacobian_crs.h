// The Jacobian Problem::Evaluate gives (residual blocks in the problem's order, the loss
// applied by Triggs' correction, each block's tangent columns through its manifold, the
// columns of `blocks` in that order, every other block held), evaluated by calling each
// cost function directly, on up to two threads (it replaced Ceres' evaluation in the
// Schur covariance, docs/performance.md). Each row is written once into its place, so
// the result does not depend on threads.
#ifndef BORESIGHT_BA_ESTIMATION_JACOBIAN_CRS_H_
#define BORESIGHT_BA_ESTIMATION_JACOBIAN_CRS_H_

#include <ceres/crs_matrix.h>
#include <ceres/problem.h>

#include <vector>

namespace boresight {

// False when a cost function fails or gives a non-finite residual or Jacobian, or a
// manifold's PlusJacobian fails.
bool EvaluateJacobianCrs(ceres::Problem* problem, const std::vector<double*>& blocks,
                         int threads, ceres::CRSMatrix* jacobian);

}  // namespace boresight

#endif  // BORESIGHT_BA_ESTIMATION_JACOBIAN_CRS_H_
