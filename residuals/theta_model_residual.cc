// The coefficient chain rule of a time-varying theta (see theta_model_residual.h).
#include "residuals/theta_model_residual.h"

#include <glog/logging.h>

namespace boresight {

ThetaModelResidual::ThetaModelResidual(std::unique_ptr<ceres::CostFunction> inner,
                                       std::vector<double> basis)
    : inner_(std::move(inner)), basis_(std::move(basis)) {
  CHECK(inner_ != nullptr);
  CHECK_EQ(inner_->parameter_block_sizes().at(0), 3);
  set_num_residuals(inner_->num_residuals());
  std::vector<int32_t>* sizes = mutable_parameter_block_sizes();
  *sizes = inner_->parameter_block_sizes();
  (*sizes)[0] = 3 * static_cast<int32_t>(1 + basis_.size());
}

bool ThetaModelResidual::Evaluate(double const* const* parameters, double* residuals,
                                  double** jacobians) const {
  const double* c = parameters[0];
  double theta[3] = {c[0], c[1], c[2]};
  for (size_t j = 0; j < basis_.size(); ++j)
    for (int a = 0; a < 3; ++a) theta[a] += basis_[j] * c[3 * (j + 1) + a];
  const size_t blocks = parameter_block_sizes().size();
  std::vector<const double*> inner_parameters(parameters, parameters + blocks);
  inner_parameters[0] = theta;
  if (jacobians == nullptr)
    return inner_->Evaluate(inner_parameters.data(), residuals, nullptr);

  const int n = num_residuals();
  std::vector<double> d_theta(jacobians[0] != nullptr ? 3 * n : 0);  // row-major n x 3
  std::vector<double*> inner_jacobians(jacobians, jacobians + blocks);
  inner_jacobians[0] = jacobians[0] != nullptr ? d_theta.data() : nullptr;
  if (!inner_->Evaluate(inner_parameters.data(), residuals, inner_jacobians.data()))
    return false;
  if (jacobians[0] == nullptr) return true;
  const int width = parameter_block_sizes()[0];
  for (int r = 0; r < n; ++r)
    for (int a = 0; a < 3; ++a) {
      const double d = d_theta[3 * r + a];
      double* row = jacobians[0] + r * width;
      row[a] = d;
      for (size_t j = 0; j < basis_.size(); ++j) row[3 * (j + 1) + a] = basis_[j] * d;
    }
  return true;
}

}  // namespace boresight
