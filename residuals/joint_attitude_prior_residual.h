// A joint zero-mean Gaussian prior on the star-tracker corrections delta of several
// exposures, N(0, Sigma) over the stacked [delta_1; ...; delta_n] (rad): the star
// tracker's error is correlated between exposures (samples shared through the
// interpolation, a Gauss-Markov drift), so independent per-image priors would count
// the same error n times (FLIGHT-DATA.md attitude_noise.csv). Residual W x with
// W^T W = Sigma^-1; n blocks of 3, Jacobian block j = W's columns 3j..3j+2.
#ifndef BORESIGHT_RESIDUALS_JOINT_ATTITUDE_PRIOR_RESIDUAL_H_
#define BORESIGHT_RESIDUALS_JOINT_ATTITUDE_PRIOR_RESIDUAL_H_

#include <ceres/cost_function.h>

#include <Eigen/Core>

namespace boresight {

// W of a covariance (square, symmetric, finite): Lambda^-1/2 V^T from its eigenvectors.
// An eigenvalue below floor_variance (> 0) is raised to it and counted in *floored: a
// combination the covariance gives (almost) no variance, e.g. two exposures at one
// epoch that share one attitude, is then known to sqrt(floor_variance) instead of
// exactly, which keeps W finite. False when the matrix is not symmetric and finite or
// has an eigenvalue below -floor_variance (not a covariance).
bool JointSqrtInformation(const Eigen::MatrixXd& covariance, double floor_variance,
                          Eigen::MatrixXd* sqrt_information, int* floored);

class JointAttitudePriorResidual final : public ceres::CostFunction {
 public:
  // sqrt_information: 3n x 3n (n >= 1, checked).
  explicit JointAttitudePriorResidual(const Eigen::MatrixXd& sqrt_information);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> w_;
};

}  // namespace boresight

#endif  // BORESIGHT_RESIDUALS_JOINT_ATTITUDE_PRIOR_RESIDUAL_H_
