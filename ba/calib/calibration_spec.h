// The boresight calibration as a specification of the estimation core
// (ba/estimation/problem_spec.h): the control sightings as measurements, theta per camera
// (held angles as given), and every nuisance quantity the image set gives a sigma for
// (marker coordinates, per-image star-tracker attitude and GPS position, the focal
// length when sigma_focal_rel > 0) free with its prior; the rest held. The solver
// (ceres_calibration.h) and the Cramer-Rao bound (at the truth) build the same spec.
#ifndef BORESIGHT_BA_CALIB_CALIBRATION_SPEC_H_
#define BORESIGHT_BA_CALIB_CALIBRATION_SPEC_H_

#include "ba/calib/ceres_calibration.h"
#include "ba/calib/sightings.h"
#include "ba/estimation/problem_spec.h"

namespace boresight {

// Every block at its measured value (theta 0, corrections 0, markers at the catalogue).
// Spec indices are the set's: camera c, image i and point k of the set.
ProblemSpec CalibrationSpec(const CalibrationData& data, const CeresCalibrationOptions& options);

}  // namespace boresight

#endif  // BORESIGHT_BA_CALIB_CALIBRATION_SPEC_H_
