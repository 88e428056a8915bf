// Collinearity (pixel reprojection) residual of one observation, whitened by sigma_px:
// d_K = C_EK*^T Exp(theta) Exp(-delta) C_JE*^T (P - R* - dR), pinhole u = -f d1/d3,
// v = f d2/d3 with f = f0 (1 + df), col = cx + u/pixel, row = cy + v/pixel.
// theta: boresight angles (C_EK = Exp(-theta) C_EK*); delta: star-tracker correction in E
// (C_JE = C_JE* Exp(delta)); dR: GPS correction (O = R* + dR); P: point in ECEF.
#ifndef BORESIGHT_RESIDUALS_COLLINEARITY_RESIDUAL_H_
#define BORESIGHT_RESIDUALS_COLLINEARITY_RESIDUAL_H_

#include <ceres/sized_cost_function.h>

#include <Eigen/Core>

#include "residuals/observation.h"

namespace boresight {

// A direction d_K from O to a point is "in front" of the camera when d3 < -1e-12 |d_K|
// (k3 points from the scene to the camera). Anything else cannot be projected.
constexpr double kInFrontCosine = 1e-12;
bool IsInFront(const Eigen::Vector3d& d_k);

// Direction O -> P in K (not normalised), m, for the given parameter values.
Eigen::Vector3d PointInCamera(const PinholeCamera& camera, const MeasuredPose& pose,
                              const Eigen::Vector3d& theta_rad,
                              const Eigen::Vector3d& delta_rad,
                              const Eigen::Vector3d& position_correction_m,
                              const Eigen::Vector3d& point_m);

// Predicted pixel (col, row) of `point_m` without Ceres, the same model as the residual.
// focal_rel is df (f = f0 (1 + df)). Returns false, leaving *pixel untouched, when the
// point is not in front of the camera (IsInFront).
bool ProjectPoint(const PinholeCamera& camera, const MeasuredPose& pose,
                  const Eigen::Vector3d& theta_rad, double focal_rel,
                  const Eigen::Vector3d& delta_rad,
                  const Eigen::Vector3d& position_correction_m,
                  const Eigen::Vector3d& point_m, Eigen::Vector2d* pixel);

// Residual ([col, row] - measured) / sigma_px, 2 values, analytic Jacobians.
// Parameter blocks, always all five (hold a block constant when it is not estimated):
//   kTheta (3, rad), kFocal (1, df), kAttitude (3, delta rad), kPosition (3, dR m),
//   kPoint (3, P m ECEF).
// Evaluate returns false, writing nothing, when the point is not in front of the camera:
// Ceres then rejects the step. The problem builder must therefore start with every point
// in front (check with ProjectPoint); Evaluate never produces NaN for such a point.
class CollinearityResidual final : public ceres::SizedCostFunction<2, 3, 1, 3, 3, 3> {
 public:
  enum Block { kTheta = 0, kFocal = 1, kAttitude = 2, kPosition = 3, kPoint = 4 };

  // Requires camera.focal_m, camera.pixel_m and observation.sigma_px > 0 (checked).
  CollinearityResidual(const PinholeCamera& camera, const MeasuredPose& pose,
                       const PixelObservation& observation);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  Eigen::Matrix3d c_ke_model_;     // C_EK*^T
  Eigen::Matrix3d c_ej_measured_;  // C_JE*^T
  Eigen::Vector3d position_m_;     // R*
  double scale_;                   // f0 / (pixel sigma): whitened px per unit d1/d3
  double col_offset_;              // (cx - col) / sigma
  double row_offset_;              // (cy - row) / sigma
};

}  // namespace boresight

#endif  // BORESIGHT_RESIDUALS_COLLINEARITY_RESIDUAL_H_
