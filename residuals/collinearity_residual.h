// Collinearity (pixel reprojection) residual of one observation, whitened by sigma_px:
// d_K = C_EK*^T Exp(theta) Exp(-delta) C_JE*^T (P - R* - dR), normalised x = -d1/d3,
// y = d2/d3, Brown-Conrady (xd, yd) = D(x, y) (ba/geometry/lens_distortion.h), f = f0 (1 + df),
// col = cx + dcx + f xd / pixel, row = cy + dcy + f yd / pixel (FLIGHT-DATA.md).
// theta: boresight angles (C_EK = Exp(-theta) C_EK*); delta: star-tracker correction in E
// (C_JE = C_JE* Exp(delta)); dR: GPS correction (O = R* + dR); P: point in ECEF.
// With the interior block all zero this is the pinhole model, bit for bit as it was
// before the block existed (tests/residuals/collinearity_interior_test.cc checks it).
#ifndef BORESIGHT_RESIDUALS_COLLINEARITY_RESIDUAL_H_
#define BORESIGHT_RESIDUALS_COLLINEARITY_RESIDUAL_H_

#include <ceres/sized_cost_function.h>

#include <Eigen/Core>
#include <string>

#include "ba/geometry/lens_distortion.h"
#include "residuals/observation.h"

namespace boresight {

// A direction d_K from O to a point is "in front" of the camera when d3 < -1e-12 |d_K|
// (k3 points from the scene to the camera). Anything else cannot be projected.
constexpr double kInFrontCosine = 1e-12;
bool IsInFront(const Eigen::Vector3d& d_k);

// The interior-orientation block: [dcx_px, dcy_px, k1, k2, k3, p1, p2]. dcx, dcy are
// corrections added to the camera's cx_px, cy_px (px); the Brown-Conrady coefficients are
// absolute (their camera.csv values start them). All zero: the pinhole camera.
constexpr int kInteriorSize = 7;
constexpr int kInteriorDistortion = 2;  // index of k1; p2 is the last
using InteriorVector = Eigen::Matrix<double, kInteriorSize, 1>;
inline BrownConrady DistortionOf(const double* interior) {
  return BrownConrady::FromArray(interior + kInteriorDistortion);
}

// Direction O -> P in K (not normalised), m, for the given parameter values. The
// interior orientation does not enter: it acts after the projection.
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
// The same with the interior orientation (blocks in the residual's order). With
// `interior` all zero *pixel is bit for bit the pinhole overload's: the distortion and
// principal-point terms are added to the pinhole pixel as one exact zero.
bool ProjectPoint(const PinholeCamera& camera, const MeasuredPose& pose,
                  const Eigen::Vector3d& theta_rad, double focal_rel,
                  const InteriorVector& interior, const Eigen::Vector3d& delta_rad,
                  const Eigen::Vector3d& position_correction_m,
                  const Eigen::Vector3d& point_m, Eigen::Vector2d* pixel);

// The inverse of the projection's camera part: the unit direction O -> point in K of
// pixel (col, row) for focal correction df and `interior` (a line of sight), through
// Undistort. d3 < 0 (in front). False, with *error naming the coefficients and the
// pixel, when Undistort refuses (the pixel lies beyond a fold of the distortion).
bool DirectionOfPixel(const PinholeCamera& camera, double focal_rel,
                      const InteriorVector& interior, const Eigen::Vector2d& pixel,
                      Eigen::Vector3d* direction_k, std::string* error);

// The normalised coordinates x = (-d1/d3, d2/d3) of d_K and s J_x_d (2x3): the Jacobian
// piece of the residual, scaled by s (the residual's whitened px per normalised unit)
// and rounded as the residual has always rounded it, (s / d3) times [-1 0 d1/d3;
// 0 1 -d2/d3]. Tests call it with s = 1. Requires d3 != 0.
Eigen::Vector2d NormalisedCoordinates(const Eigen::Vector3d& d_k, double s,
                                      Eigen::Matrix<double, 2, 3>* s_J_x_d);

// Residual ([col, row] - measured) / sigma_px, 2 values, analytic Jacobians.
// Parameter blocks, always all six (hold a block constant when it is not estimated):
//   kTheta (3, rad), kFocal (1, df), kInterior (7, [dcx_px, dcy_px, k1, k2, k3, p1, p2]),
//   kAttitude (3, delta rad), kPosition (3, dR m), kPoint (3, P m ECEF).
// Evaluate returns false, writing nothing, when the point is not in front of the camera:
// Ceres then rejects the step. The problem builder must therefore start with every point
// in front (check with ProjectPoint); Evaluate never produces NaN for such a point.
class CollinearityResidual final
    : public ceres::SizedCostFunction<2, 3, 1, kInteriorSize, 3, 3, 3> {
 public:
  enum Block {
    kTheta = 0,
    kFocal = 1,
    kInterior = 2,
    kAttitude = 3,
    kPosition = 4,
    kPoint = 5
  };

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
  double inv_sigma_;               // 1 / sigma: whitened px per px of dcx, dcy
};

}  // namespace boresight

#endif  // BORESIGHT_RESIDUALS_COLLINEARITY_RESIDUAL_H_
