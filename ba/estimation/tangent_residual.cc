// One residual block's evaluation (see tangent_residual.h).
#include "ba/estimation/tangent_residual.h"

#include <cmath>

#include "ba/estimation/loss_correction.h"

namespace boresight {

bool TangentResidual::Evaluate(const ceres::CostFunction& cost,
                               const ceres::LossFunction* loss,
                               const TangentParameter* params, int count,
                               bool jacobians) {
  const int nr = cost.num_residuals();
  rows_ = nr;
  const size_t n = static_cast<size_t>(count);
  if (ambient_.size() < n) {
    ambient_.resize(n);
    tangent_.resize(n);
  }
  ambient_ptrs_.assign(n, nullptr);
  jacobian_.assign(n, nullptr);
  param_ptrs_.resize(n);
  residual_.resize(nr);
  for (int k = 0; k < count; ++k) {
    param_ptrs_[k] = params[k].values;
    if (jacobians && params[k].wanted) {
      ambient_[k].resize(static_cast<size_t>(nr) * params[k].ambient);
      ambient_ptrs_[k] = ambient_[k].data();
    }
  }
  double* res = residual_.data();
  if (!cost.Evaluate(param_ptrs_.data(), res, jacobians ? ambient_ptrs_.data() : nullptr))
    return false;
  double sq = 0.0;
  for (int a = 0; a < nr; ++a) {
    if (!std::isfinite(res[a])) return false;
    sq += res[a] * res[a];
  }
  double rho[3] = {sq, 1.0, 0.0};
  if (loss) loss->Evaluate(sq, rho);
  half_rho_ = 0.5 * rho[0];
  if (!jacobians) return true;

  for (int k = 0; k < count; ++k) {
    const TangentParameter& p = params[k];
    if (!p.wanted) continue;
    if (!p.manifold) {
      jacobian_[k] = ambient_[k].data();  // the ambient Jacobian is the tangent one
    } else {
      const RowMajorMatrix* plus = p.plus;
      if (!plus) {
        plus_.resize(p.ambient, p.tangent);
        if (!p.manifold->PlusJacobian(p.values, plus_.data())) return false;
        plus = &plus_;
      }
      tangent_[k].resize(static_cast<size_t>(nr) * p.tangent);
      Eigen::Map<RowMajorMatrix> jt(tangent_[k].data(), nr, p.tangent);
      jt.noalias() =
          Eigen::Map<const RowMajorMatrix>(ambient_[k].data(), nr, p.ambient) * *plus;
      jacobian_[k] = tangent_[k].data();
    }
    for (int v = 0; v < nr * p.tangent; ++v)
      if (!std::isfinite(jacobian_[k][v])) return false;
  }
  if (loss) {
    const LossCorrection correction(sq, rho);
    for (int k = 0; k < count; ++k)
      if (params[k].wanted)
        correction.CorrectJacobian(res, nr, params[k].tangent, jacobian_[k]);
    for (int a = 0; a < nr; ++a) res[a] *= correction.residual_scaling;
  }
  return true;
}

}  // namespace boresight
