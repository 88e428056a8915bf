// Triggs' correction of a residual block under a robust loss rho (Ceres' Corrector): the
// Gauss-Newton model of 1/2 rho(|r|^2) is that of 1/2 |r~|^2 with
//   r~ = residual_scaling r,   J~ = sqrt(rho') (J - alpha_sq_norm r r^T J),
// alpha the root of 1/2 alpha^2 - alpha - rho'' |r|^2 / rho' = 0 below 1. Applied by
// tangent_residual.h for the batched Schur step and the covariance's Jacobian, as Ceres
// does, so the three see one model.
#ifndef BORESIGHT_BA_ESTIMATION_LOSS_CORRECTION_H_
#define BORESIGHT_BA_ESTIMATION_LOSS_CORRECTION_H_

#include <cmath>

namespace boresight {

struct LossCorrection {
  double sqrt_rho1 = 1.0;
  double residual_scaling = 1.0;
  double alpha_sq_norm = 0.0;

  // For a residual of squared norm sq with rho = [rho(sq), rho'(sq), rho''(sq)].
  LossCorrection(double sq, const double rho[3]) {
    sqrt_rho1 = std::sqrt(rho[1]);
    residual_scaling = sqrt_rho1;
    if (sq > 0.0 && rho[2] > 0.0) {
      const double alpha = 1.0 - std::sqrt(1.0 + 2.0 * sq * rho[2] / rho[1]);
      residual_scaling = sqrt_rho1 / (1.0 - alpha);
      alpha_sq_norm = alpha / sq;
    }
  }

  // J (row-major, rows x cols) of the residual r (before its scaling) in place.
  void CorrectJacobian(const double* r, int rows, int cols, double* j) const {
    if (alpha_sq_norm != 0.0) {
      for (int c = 0; c < cols; ++c) {
        double rj = 0.0;  // (r^T J)_c
        for (int a = 0; a < rows; ++a) rj += r[a] * j[a * cols + c];
        for (int a = 0; a < rows; ++a) j[a * cols + c] -= alpha_sq_norm * r[a] * rj;
      }
    }
    for (int v = 0; v < rows * cols; ++v) j[v] *= sqrt_rho1;
  }
};

}  // namespace boresight

#endif  // BORESIGHT_BA_ESTIMATION_LOSS_CORRECTION_H_
