// Gaussian prior: linear in its block; W from the Cholesky factor of the information of
// the free components (the covariance is inverted on the free subspace only, so held
// angles with zero variance do not make it singular).
#include "residuals/gaussian_prior_residual.h"

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <algorithm>
#include <vector>

namespace boresight {

bool SqrtInformationOf(const Eigen::MatrixXd& covariance, const std::vector<int>& held,
                       Eigen::MatrixXd* sqrt_information) {
  const int size = static_cast<int>(covariance.rows());
  std::vector<int> free;
  for (int i = 0; i < size; ++i)
    if (std::find(held.begin(), held.end(), i) == held.end()) free.push_back(i);
  const int n = static_cast<int>(free.size());
  Eigen::MatrixXd sub(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) sub(i, j) = covariance(free[i], free[j]);
  if (covariance.cols() != size || !sub.allFinite() ||
      (sub - sub.transpose()).norm() > 1e-9 * sub.norm())
    return false;
  Eigen::LLT<Eigen::MatrixXd> cov_llt(sub);
  if (n > 0 && cov_llt.info() != Eigen::Success) return false;
  // information = sub^-1 = U^T U with U upper triangular: the Cholesky of the inverse.
  const Eigen::MatrixXd information = cov_llt.solve(Eigen::MatrixXd::Identity(n, n));
  Eigen::LLT<Eigen::MatrixXd> info_llt(information);
  if (n > 0 && info_llt.info() != Eigen::Success) return false;
  const Eigen::MatrixXd upper = info_llt.matrixU();
  *sqrt_information = Eigen::MatrixXd::Zero(size, size);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) (*sqrt_information)(free[i], free[j]) = upper(i, j);
  return true;
}

bool SqrtInformationOf(const Eigen::Matrix3d& covariance, const Eigen::Vector3i& held,
                       Eigen::Matrix3d* sqrt_information) {
  std::vector<int> held_indices;
  for (int i = 0; i < 3; ++i)
    if (held[i] != 0) held_indices.push_back(i);
  Eigen::MatrixXd w;
  if (!SqrtInformationOf(Eigen::MatrixXd(covariance), held_indices, &w)) return false;
  *sqrt_information = w;
  return true;
}

GaussianPriorResidual::GaussianPriorResidual(const Eigen::Vector3d& mean,
                                             const Eigen::Matrix3d& sqrt_information)
    : mean_(mean), sqrt_information_(sqrt_information) {}

bool GaussianPriorResidual::Evaluate(double const* const* parameters, double* residuals,
                                     double** jacobians) const {
  const Eigen::Map<const Eigen::Vector3d> x(parameters[0]);
  Eigen::Map<Eigen::Vector3d>{residuals} = sqrt_information_ * (x - mean_);
  if (jacobians == nullptr || jacobians[0] == nullptr) return true;
  Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>{jacobians[0]} =
      sqrt_information_;
  return true;
}

GaussianBlockPriorResidual::GaussianBlockPriorResidual(
    const Eigen::VectorXd& mean, const Eigen::MatrixXd& sqrt_information)
    : mean_(mean), sqrt_information_(sqrt_information) {
  set_num_residuals(static_cast<int>(mean.size()));
  mutable_parameter_block_sizes()->push_back(static_cast<int>(mean.size()));
}

bool GaussianBlockPriorResidual::Evaluate(double const* const* parameters,
                                          double* residuals, double** jacobians) const {
  const Eigen::Index n = mean_.size();
  const Eigen::Map<const Eigen::VectorXd> x(parameters[0], n);
  Eigen::Map<Eigen::VectorXd>(residuals, n) = sqrt_information_ * (x - mean_);
  if (jacobians == nullptr || jacobians[0] == nullptr) return true;
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      jacobians[0], n, n) = sqrt_information_;
  return true;
}

}  // namespace boresight
