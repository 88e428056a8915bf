// The paper's measurement equation (1) for one marker sighting, at the current estimate
// theta of the camera's boresight angles: z = e_J*(theta) - e_J and G = -dz/dtheta, so
// that z = G (theta_true - theta) to first order (at theta = 0, G = -C_JE Phi(e_E), the
// paper's matrix). Evaluated through residuals/DirectionResidual, the same code Ceres uses.
#ifndef BORESIGHT_BA_CALIB_DIRECTION_EQUATIONS_H_
#define BORESIGHT_BA_CALIB_DIRECTION_EQUATIONS_H_

#include <Eigen/Core>

#include "ba/calib/sightings.h"
#include "ba/model/image_set.h"

namespace boresight {

struct DirectionEquation {
  Eigen::Vector3d z = Eigen::Vector3d::Zero();  // e_J* - e_J (unitless)
  Eigen::Matrix3d g = Eigen::Matrix3d::Zero();  // -dz/dtheta
};

DirectionEquation EvaluateDirection(const Camera& camera, const Sighting& sighting,
                                    const Eigen::Vector3d& theta_rad);

// Expected noise (rad) of a sighting's direction: pixel sigma over the focal length,
// star-tracker sigma across its axis, GPS and marker sigmas over the range, added in
// quadrature. The weight of equation (1) and the fuzzy observer's default r.
double DirectionSigma(const ImageSet& set, const Sighting& sighting);

}  // namespace boresight

#endif  // BORESIGHT_BA_CALIB_DIRECTION_EQUATIONS_H_
