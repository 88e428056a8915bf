// A Gaussian prior N(mean, covariance) on a block as a whitened residual W (x - mean),
// W^T W = covariance^-1 on the free components: the calibrated boresight angles theta
// with their covariance (a 3-vector), or a theta model's [theta0; terms] (3 (1 + m)),
// carried into geo-referencing. Components held constant (a SubsetManifold in the
// problem) get zero rows and columns of W.
#ifndef BORESIGHT_RESIDUALS_GAUSSIAN_PRIOR_RESIDUAL_H_
#define BORESIGHT_RESIDUALS_GAUSSIAN_PRIOR_RESIDUAL_H_

#include <ceres/cost_function.h>
#include <ceres/sized_cost_function.h>

#include <Eigen/Core>
#include <vector>

namespace boresight {

// The square-root information W of `covariance` restricted to the components whose
// `held` entry is 0 (upper triangular on them, zero elsewhere). False when that part of
// the covariance is not symmetric positive definite (then *sqrt_information is unset).
bool SqrtInformationOf(const Eigen::Matrix3d& covariance, const Eigen::Vector3i& held,
                       Eigen::Matrix3d* sqrt_information);

// The same for a covariance of any size n: `held` lists the held components (indices
// in [0, n)).
bool SqrtInformationOf(const Eigen::MatrixXd& covariance, const std::vector<int>& held,
                       Eigen::MatrixXd* sqrt_information);

// Residual W (x - mean), 3 values; one block x (3, same units as mean). Jacobian W.
class GaussianPriorResidual final : public ceres::SizedCostFunction<3, 3> {
 public:
  // sqrt_information: W as given by SqrtInformationOf (any 3x3 matrix is accepted).
  GaussianPriorResidual(const Eigen::Vector3d& mean,
                        const Eigen::Matrix3d& sqrt_information);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  Eigen::Vector3d mean_;
  Eigen::Matrix<double, 3, 3, Eigen::RowMajor> sqrt_information_;
};

// Residual W (x - mean), n = mean.size() values; one block x (n). Jacobian W. The
// same prior as GaussianPriorResidual for a block wider than 3.
class GaussianBlockPriorResidual final : public ceres::CostFunction {
 public:
  // sqrt_information: n x n.
  GaussianBlockPriorResidual(const Eigen::VectorXd& mean,
                             const Eigen::MatrixXd& sqrt_information);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  Eigen::VectorXd mean_;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>
      sqrt_information_;
};

}  // namespace boresight

#endif  // BORESIGHT_RESIDUALS_GAUSSIAN_PRIOR_RESIDUAL_H_
