// The joint attitude prior (see joint_attitude_prior_residual.h).
#include "residuals/joint_attitude_prior_residual.h"

#include <glog/logging.h>

#include <Eigen/Eigenvalues>

namespace boresight {

bool JointSqrtInformation(const Eigen::MatrixXd& covariance, double floor_variance,
                          Eigen::MatrixXd* sqrt_information, int* floored) {
  *floored = 0;
  const Eigen::Index n = covariance.rows();
  if (n == 0 || covariance.cols() != n || !covariance.allFinite() || !(floor_variance > 0.0))
    return false;
  // Symmetric to rounding: the covariance is a sum of W S W^T terms.
  if ((covariance - covariance.transpose()).cwiseAbs().maxCoeff() >
      1e-12 * covariance.cwiseAbs().maxCoeff())
    return false;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(
      0.5 * (covariance + covariance.transpose()));
  if (eigen.info() != Eigen::Success) return false;
  Eigen::VectorXd lambda = eigen.eigenvalues();
  if (lambda.minCoeff() < -floor_variance) return false;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (lambda[i] < floor_variance) {
      lambda[i] = floor_variance;
      ++*floored;
    }
  }
  *sqrt_information = lambda.cwiseSqrt().cwiseInverse().asDiagonal() *
                      eigen.eigenvectors().transpose();
  return true;
}

JointAttitudePriorResidual::JointAttitudePriorResidual(const Eigen::MatrixXd& sqrt_information)
    : w_(sqrt_information) {
  CHECK_GT(w_.rows(), 0);
  CHECK_EQ(w_.rows(), w_.cols());
  CHECK_EQ(w_.rows() % 3, 0);
  set_num_residuals(static_cast<int>(w_.rows()));
  for (Eigen::Index j = 0; j < w_.cols() / 3; ++j) mutable_parameter_block_sizes()->push_back(3);
}

bool JointAttitudePriorResidual::Evaluate(double const* const* parameters, double* residuals,
                                          double** jacobians) const {
  const Eigen::Index n = w_.cols() / 3;
  Eigen::VectorXd x(w_.cols());
  for (Eigen::Index j = 0; j < n; ++j)
    x.segment<3>(3 * j) = Eigen::Map<const Eigen::Vector3d>(parameters[j]);
  Eigen::Map<Eigen::VectorXd>(residuals, w_.rows()) = w_ * x;
  if (jacobians == nullptr) return true;
  for (Eigen::Index j = 0; j < n; ++j) {
    if (jacobians[j] == nullptr) continue;
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(jacobians[j],
                                                                         w_.rows(), 3) =
        w_.middleCols<3>(3 * j);
  }
  return true;
}

}  // namespace boresight
