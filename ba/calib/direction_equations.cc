// Equation (1) for the reference solvers through DirectionResidual (no second copy of
// the model), and the expected direction noise that weights it.
#include "ba/calib/direction_equations.h"

#include <cmath>

#include "ba/calib/problem_terms.h"
#include "residuals/direction_residual.h"

namespace boresight {

DirectionEquation EvaluateDirection(const Camera& camera, const Sighting& s,
                                    const Eigen::Vector3d& theta_rad) {
  DirectionLinearization lin;
  // A marker at the spacecraft's own position has no direction; the reader's geometry
  // (hundreds of km of range) never produces one, and then z = 0, G = 0 adds nothing.
  EvaluateDirectionEquation(PinholeOf(camera), PoseOf(s), s.col_px, s.row_px, theta_rad,
                            0.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                            s.point_m, &lin);
  return DirectionEquation{lin.z, lin.g};
}

double DirectionSigma(const ImageSet& set, const Sighting& s) {
  const Camera& camera = set.cameras[s.camera];
  const Point& point = set.points[s.point];
  const double range = (s.position_m - s.point_m).norm();
  const double pixel = s.sigma_px * camera.pixel_m / camera.focal_m;
  // Across the optical axis the star tracker contributes its axis-1/2 sigmas.
  const Eigen::Vector3d st = s.sigma_st_rad;
  const double attitude2 = 0.5 * (st[0] * st[0] + st[1] * st[1]);
  double marker2 = 0.0;
  if (point.sigma_e_m && point.sigma_n_m)
    marker2 = 0.5 * (*point.sigma_e_m * *point.sigma_e_m + *point.sigma_n_m * *point.sigma_n_m);
  const double position2 = s.sigma_pos_m * s.sigma_pos_m;
  return std::sqrt(pixel * pixel + attitude2 + (position2 + marker2) / (range * range));
}

}  // namespace boresight
