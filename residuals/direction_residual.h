// Direction residual of one observation, the paper's eq. (1) whitened by sigma (rad):
// z = e_J* - e_J, e_J* = C_JE* Exp(delta) Exp(-theta) C_EK* e_K with e_K the unit vector
// point -> O in K of the measured pixel at focal f0 (1 + df), e_K = -normalize([u, -v,
// -f]); e_J = (O - P) / |O - P|, O = R* + dR. Same parameters as CollinearityResidual.
#ifndef BORESIGHT_RESIDUALS_DIRECTION_RESIDUAL_H_
#define BORESIGHT_RESIDUALS_DIRECTION_RESIDUAL_H_

#include <ceres/sized_cost_function.h>

#include <Eigen/Core>

#include "residuals/observation.h"

namespace boresight {

// Residual z / sigma, 3 values (rank 2: z is nearly normal to e_J), analytic Jacobians.
// Parameter blocks, always all five: kTheta (3, rad), kFocal (1, df), kAttitude (3, delta
// rad), kPosition (3, dR m), kPoint (3, P m ECEF). Evaluate returns false, writing
// nothing, only when P coincides with O (no direction).
class DirectionResidual final : public ceres::SizedCostFunction<3, 3, 1, 3, 3, 3> {
 public:
  enum Block { kTheta = 0, kFocal = 1, kAttitude = 2, kPosition = 3, kPoint = 4 };

  // The pixel's sigma_px is not used: the direction's sigma_rad (> 0, checked) is.
  // Requires camera.focal_m, camera.pixel_m > 0 (checked).
  DirectionResidual(const PinholeCamera& camera, const MeasuredPose& pose, double col_px,
                    double row_px, double sigma_rad);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  Eigen::Matrix3d c_ek_model_;     // C_EK*
  Eigen::Matrix3d c_je_measured_;  // C_JE*
  Eigen::Vector3d position_m_;     // R*
  double u_m_;                     // (col - cx) pixel, m
  double minus_v_m_;               // -(row - cy) pixel, m
  double focal_m_;                 // f0
  double inv_sigma_;               // 1 / sigma_rad
};

// The paper's equation (1) at the current estimates, for the reference solvers.
struct DirectionLinearization {
  Eigen::Vector3d z = Eigen::Vector3d::Zero();  // e_J* - e_J (unitless)
  // G = -dz/dtheta, so that z = G (theta_true - theta) to first order; at theta = 0,
  // delta = 0 it is the paper's G = -C_JE Phi(e_E), e_E = C_EK* e_K. (Note the sign:
  // the Jacobian block kTheta of DirectionResidual is +dz/dtheta / sigma = -G / sigma.)
  Eigen::Matrix3d g = Eigen::Matrix3d::Zero();
};

// z and G of one observation, computed by DirectionResidual::Evaluate (the same code
// Ceres uses). Returns false, leaving *equation untouched, when P coincides with O.
bool EvaluateDirectionEquation(const PinholeCamera& camera, const MeasuredPose& pose,
                               double col_px, double row_px,
                               const Eigen::Vector3d& theta_rad, double focal_rel,
                               const Eigen::Vector3d& delta_rad,
                               const Eigen::Vector3d& position_correction_m,
                               const Eigen::Vector3d& point_m,
                               DirectionLinearization* equation);

}  // namespace boresight

#endif  // BORESIGHT_RESIDUALS_DIRECTION_RESIDUAL_H_
