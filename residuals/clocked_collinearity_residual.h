// The collinearity residual of an exposure whose epoch carries a clock correction dt
// (FLIGHT-DATA.md: true epoch = t_utc + time_offset_s + dt): the measured pose moves
// along the telemetry's motion at the model epoch, to second order in dt,
//   C_JE*(dt) = C_JE* Exp(rate dt + rate_dot dt^2 / 2),
//   R*(dt)    = R* + velocity dt + acceleration dt^2 / 2,
// and the rest is CollinearityResidual (residuals/collinearity_residual.h) unchanged.
// Second order is exact enough: the neglected third-order terms are jerk dt^3 / 6, about
// 1e-6 m and 1e-9 rad at dt = 0.1 s on a low orbit, against 1 mm of interpolation error.
#ifndef BORESIGHT_RESIDUALS_CLOCKED_COLLINEARITY_RESIDUAL_H_
#define BORESIGHT_RESIDUALS_CLOCKED_COLLINEARITY_RESIDUAL_H_

#include <ceres/sized_cost_function.h>

#include "residuals/collinearity_residual.h"
#include "residuals/observation.h"

namespace boresight {

// The pose of `pose` moved by dt_s seconds along its motion (the formulas above); its
// rates are carried over unchanged. dt_s = 0 returns the pose's values bit for bit.
MeasuredPose ShiftedPose(const MeasuredPose& pose, double dt_s);

// Residual ([col, row] - measured) / sigma_px, 2 values, analytic Jacobians. Blocks: the
// six of CollinearityResidual in its order, then kClock (1, dt s). With dt = 0 the
// residual and the six Jacobians are CollinearityResidual's at the pose, bit for bit.
// d r / d dt = J_r_P (C_JE* Phi(u) J_l(phi) phi' - R*'(dt)), u = C_JE*^T (P - R*(dt) - dR),
// phi = rate dt + rate_dot dt^2 / 2 (d(Exp(phi)^T u)/d phi = Exp(phi)^T Phi(u) J_l(phi)).
class ClockedCollinearityResidual final
    : public ceres::SizedCostFunction<2, 3, 1, kInteriorSize, 3, 3, 3, 1> {
 public:
  static constexpr int kClock = 6;

  // Requires what CollinearityResidual requires (checked there).
  ClockedCollinearityResidual(const PinholeCamera& camera, const MeasuredPose& pose,
                              const PixelObservation& observation);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  PinholeCamera camera_;
  MeasuredPose pose_;
  PixelObservation observation_;
};

}  // namespace boresight

#endif  // BORESIGHT_RESIDUALS_CLOCKED_COLLINEARITY_RESIDUAL_H_
