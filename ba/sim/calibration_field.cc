// The calibration-field scenario (see calibration_field.h). Gaussian centroid noise of
// 0.3 px instead of rounding: the efficiency of the estimator against its Cramer-Rao
// bound is a statement about Gaussian errors.
#include "ba/sim/calibration_field.h"

namespace boresight {

ScenarioOptions CalibrationFieldScenario(FieldCamera camera) {
  ScenarioOptions o;
  o.pitches_rad = {15.0 * kDegToRad, 7.5 * kDegToRad, 0.0, -7.5 * kDegToRad,
                   -15.0 * kDegToRad};
  o.rounding = false;
  o.centroid_sigma_px = 0.3;
  o.marker_relief_m = 500.0;
  if (camera == FieldCamera::kNarrow) {
    o.marker_grid_n = 8;
    o.marker_grid_side_m = 6000.0;
    o.model_distortion.k1 = 0.0;
    o.sigma_interior << 2.0, 2.0, 1e-3, 0.0, 0.0, 0.0, 0.0;
  } else {
    o.ground_resolution_m = 50.0;
    o.pixel_m = 5.5e-6;
    o.marker_grid_n = 12;
    o.marker_grid_side_m = 200e3;
    o.model_distortion.k1 = -0.05;
    o.sigma_interior << 2.0, 2.0, 0.01, 0.01, 0.0, 1e-4, 1e-4;
  }
  return o;
}

}  // namespace boresight
