// The one covariance entry point of the estimation core (ComputeCovariances) and its
// dense and sparse methods; the Schur method is schur_covariance.h. Covariance of chosen
// parameter blocks of a solved Ceres problem, from the Gauss-Newton information J^T J at
// the solution (loss functions applied). Columns are Jacobi-scaled
// before factorising, so a problem mixing radians (information 1e12) and metres
// (information 1) is judged by its geometry, not its units; a rank deficiency is
// reported with its figure instead of printing numbers.
#ifndef BORESIGHT_BA_ESTIMATION_COVARIANCE_H_
#define BORESIGHT_BA_ESTIMATION_COVARIANCE_H_

#include <ceres/problem.h>

#include <Eigen/Core>
#include <functional>
#include <string>
#include <utility>
#include <vector>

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
  // Threads for the Schur method's evaluation of the Jacobian (jacobian_crs.h: each
  // residual block's rows are written in place, so the result does not depend on them).
  int threads = 1;
};

// A tangent-space covariance of block b mapped back through its manifold (a selection
// matrix for SubsetManifold: held coordinates get zero rows and columns).
Eigen::MatrixXd TangentToAmbientCovariance(ceres::Problem* problem, const double* b,
                                           const Eigen::MatrixXd& tangent_cov);

// d(ambient)/d(tangent) of block b at its value (identity without a manifold): the
// map of a tangent-space covariance, also between two blocks (P_a C_ab P_b^T).
Eigen::MatrixXd AmbientFromTangent(ceres::Problem* problem, const double* b);

// The joint ambient covariance of `blocks` (concatenated in order) from a tangent-space
// one: tangent_block(a, b) gives the tangent covariance of blocks a and b, or false for
// a block outside it (its rows and columns stay zero). The dense and the Schur methods
// read their CovarianceResult::joint through it.
Eigen::MatrixXd JointAmbientCovariance(
    ceres::Problem* problem, const std::vector<const double*>& blocks,
    const std::function<bool(const double*, const double*, Eigen::MatrixXd*)>&
        tangent_block);

enum class CovarianceMethod {
  kAuto,    // kSchur when blocks to eliminate are given, else kDense up to
            // max_dense_columns free parameters, else kSparse
  kDense,   // eigen-decomposition of the whole scaled information
  kSparse,  // sparse LDL^T, one solve per wanted column
  kSchur,   // points eliminated once, reduced system inverted once (schur_covariance.h)
};
const char* CovarianceMethodName(CovarianceMethod method);  // "auto", "dense", ...

struct CovarianceRequest {
  // Blocks whose marginal covariance is wanted (a constant block gets zeros).
  std::vector<const double*> blocks;
  // Point blocks (each residual touches at most one) whose marginals are wanted too;
  // kSchur eliminates them, the other methods treat them as more blocks.
  std::vector<const double*> eliminated;
  std::vector<std::string> eliminated_names;  // for messages ("point M2")
  // kSchur: an eliminated block whose own information is rank-deficient is dropped with
  // its rows (listed in CovarianceResult::dropped) instead of failing the call.
  bool drop_singular = false;
  CovarianceMethod method = CovarianceMethod::kAuto;
  // Also the joint covariance of `blocks` (CovarianceResult::joint): for a few blocks
  // whose correlations a report shows (its size is the square of theirs).
  bool joint = false;
};

struct CovarianceResult {
  std::vector<Eigen::MatrixXd> blocks;      // ambient space, in request order
  // The joint covariance of `blocks` (ambient, concatenated in request order: block i's
  // diagonal block is blocks[i]), where their correlations are read; empty when the
  // method gave marginal blocks only (sparse).
  Eigen::MatrixXd joint;
  std::vector<Eigen::MatrixXd> eliminated;  // in request order; empty when not computed,
                                            // 0x0 for a dropped block
  std::vector<std::pair<int, double>> dropped;  // eliminated index, condition of its W_k
  CovarianceMethod method = CovarianceMethod::kAuto;  // the method that gave `blocks`
                                                      // (kAuto: the Schur fallback)
  // kAuto only: why the eliminated blocks have no covariance when the Schur method
  // failed and `blocks` came from the dense or sparse method instead.
  std::string eliminated_failure;
  // kSchur only: the parts the reduced system was held in (schur_covariance.h) and the
  // columns they share.
  int reduced_parts = 0;
  int reduced_shared = 0;
};

// The one entry point: every estimator and every bound of the core asks here. False
// with *error when `blocks` cannot be given (singular or ill-conditioned information,
// too many columns for the method); with kAuto, a failing Schur method falls back to the
// dense/sparse one for `blocks` alone (the angles' covariance is not lost with the
// points').
bool ComputeCovariances(ceres::Problem* problem, const CovarianceRequest& request,
                        const CovarianceOptions& options, CovarianceResult* result,
                        std::string* error);

// The Jacobi-scaled inverse of a dense information matrix (the dense method's algebra,
// shared with the bound's split by error source): false with *error when a parameter
// has no information or the scaled condition number exceeds options.max_condition.
bool InvertInformation(const Eigen::MatrixXd& information, const CovarianceOptions& options,
                       Eigen::MatrixXd* inverse, std::string* error);

// The dense J^T J of the residual blocks `residual_blocks` (all when empty) over the
// problem's free blocks, in address order; *first_column of each free block.
bool DenseInformation(ceres::Problem* problem,
                      const std::vector<ceres::ResidualBlockId>& residual_blocks,
                      Eigen::MatrixXd* information,
                      std::vector<std::pair<const double*, int>>* first_column,
                      std::string* error);

// The dense or sparse method. The marginal covariance of each block in `blocks` (tangent
// space of each block; a held angle of a SubsetManifold block gets a zero row and
// column). All non-constant blocks of the problem are marginalised. Returns false with
// *error when the information is singular or too ill-conditioned. `joint` (optional): the
// joint covariance of `blocks` as CovarianceResult::joint, left empty by the sparse path.
bool MarginalCovariances(ceres::Problem* problem,
                         const std::vector<const double*>& blocks,
                         const CovarianceOptions& options,
                         std::vector<Eigen::MatrixXd>* covariances, std::string* error,
                         Eigen::MatrixXd* joint = nullptr);

}  // namespace boresight

#endif  // BORESIGHT_BA_ESTIMATION_COVARIANCE_H_
