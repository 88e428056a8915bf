// Geodetic height residual (h(P) - h0) / sigma_h: puts a point at a known height above
// the WGS 84 ellipsoid (single-image geo-referencing, terrain). h(P) is exact
// (GeographicLib); its gradient is the up unit vector at P's geodetic lat/lon (the
// ellipsoid normal), also exact, not a linearisation.
#ifndef BORESIGHT_RESIDUALS_HEIGHT_RESIDUAL_H_
#define BORESIGHT_RESIDUALS_HEIGHT_RESIDUAL_H_

#include <ceres/sized_cost_function.h>

namespace boresight {

// One residual, one block: P (3, m ECEF).
class HeightResidual final : public ceres::SizedCostFunction<1, 3> {
 public:
  // height_m: target ellipsoidal height h0, m; sigma_m: > 0 (checked).
  HeightResidual(double height_m, double sigma_m);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  double height_m_;
  double inv_sigma_;
};

}  // namespace boresight

#endif  // BORESIGHT_RESIDUALS_HEIGHT_RESIDUAL_H_
