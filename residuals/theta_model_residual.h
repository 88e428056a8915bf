// A measurement residual whose boresight angles follow a model over time
// (ba/model/theta_model.h): the wrapped residual's theta block (block 0, 3 values) is
// replaced by the camera's coefficients [theta0; term_1; ...; term_m] (3 (1 + m)), and
// the exposure's theta = theta0 + sum_j basis_j term_j is handed to it. The Jacobian
// of the coefficients is the wrapped one's, d r / d theta, times [I, basis_1 I, ...]:
// the chain rule of a linear map, exact.
#ifndef BORESIGHT_RESIDUALS_THETA_MODEL_RESIDUAL_H_
#define BORESIGHT_RESIDUALS_THETA_MODEL_RESIDUAL_H_

#include <ceres/cost_function.h>

#include <memory>
#include <vector>

namespace boresight {

class ThetaModelResidual final : public ceres::CostFunction {
 public:
  // `inner`: any residual whose block 0 is theta (3); `basis`: the exposure's basis of
  // the terms after theta0 (ThetaModel::Basis), m values. Owns inner.
  ThetaModelResidual(std::unique_ptr<ceres::CostFunction> inner,
                     std::vector<double> basis);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  std::unique_ptr<ceres::CostFunction> inner_;
  std::vector<double> basis_;
};

}  // namespace boresight

#endif  // BORESIGHT_RESIDUALS_THETA_MODEL_RESIDUAL_H_
