// The autodiff twin of CollinearityResidual: the same model spelled out with angle-axis
// rotations from ceres/rotation.h and the Brown-Conrady formulas exactly as
// FLIGHT-DATA.md writes them, with no call into the analytic code. Shared by the
// residual test (values and Jacobians compared) and by boresight_bench
// (BM_CollinearityAutoDiff), so there is exactly one twin to keep in step.
#ifndef BORESIGHT_TESTS_RESIDUALS_COLLINEARITY_TWIN_H_
#define BORESIGHT_TESTS_RESIDUALS_COLLINEARITY_TWIN_H_

#include <ceres/autodiff_cost_function.h>
#include <ceres/rotation.h>

#include <cmath>
#include <memory>

#include "residuals/observation.h"

namespace boresight {
namespace testing {

struct CollinearityTwin {
  PinholeCamera camera;
  MeasuredPose pose;
  PixelObservation observation;

  // interior: [dcx_px, dcy_px, k1, k2, k3, p1, p2].
  template <typename T>
  bool operator()(const T* theta, const T* focal_rel, const T* interior, const T* delta,
                  const T* dr, const T* point, T* residual) const {
    T w[3], a[3], b[3], c[3], d[3];
    for (int i = 0; i < 3; ++i) w[i] = point[i] - pose.position_m[i] - dr[i];
    for (int i = 0; i < 3; ++i) {  // a = C_JE*^T w
      a[i] = T(0.0);
      for (int j = 0; j < 3; ++j) a[i] += pose.c_je_measured(j, i) * w[j];
    }
    const T minus_delta[3] = {-delta[0], -delta[1], -delta[2]};
    ceres::AngleAxisRotatePoint(minus_delta, a, b);
    ceres::AngleAxisRotatePoint(theta, b, c);
    for (int i = 0; i < 3; ++i) {  // d = C_EK*^T c
      d[i] = T(0.0);
      for (int j = 0; j < 3; ++j) d[i] += camera.c_ek_model(j, i) * c[j];
    }
    using std::sqrt;
    if (!(d[2] < -1e-12 * sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]))) return false;
    const T x = -d[0] / d[2];
    const T y = d[1] / d[2];
    const T& k1 = interior[2];
    const T& k2 = interior[3];
    const T& k3 = interior[4];
    const T& p1 = interior[5];
    const T& p2 = interior[6];
    const T r2 = x * x + y * y;
    const T radial = 1.0 + k1 * r2 + k2 * r2 * r2 + k3 * r2 * r2 * r2;
    const T xd = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x);
    const T yd = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y;
    const T f = camera.focal_m * (1.0 + focal_rel[0]);
    const T col = camera.cx_px + interior[0] + f * xd / camera.pixel_m;
    const T row = camera.cy_px + interior[1] + f * yd / camera.pixel_m;
    residual[0] = (col - observation.col_px) / observation.sigma_px;
    residual[1] = (row - observation.row_px) / observation.sigma_px;
    return true;
  }
};

using CollinearityTwinCost =
    ceres::AutoDiffCostFunction<CollinearityTwin, 2, 3, 1, 7, 3, 3, 3>;

inline std::unique_ptr<ceres::CostFunction> MakeTwin(
    const PinholeCamera& camera, const MeasuredPose& pose,
    const PixelObservation& observation) {
  return std::make_unique<CollinearityTwinCost>(
      new CollinearityTwin{camera, pose, observation});
}

}  // namespace testing
}  // namespace boresight

#endif  // BORESIGHT_TESTS_RESIDUALS_COLLINEARITY_TWIN_H_
