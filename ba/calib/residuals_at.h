// Pixel residuals (predicted - measured) of a set's observations at chosen values,
// for the reports: at the model before any adjustment (theta 0, camera.csv's focal
// length and interior, the measured poses, the catalogue markers, other points at a
// given start), and at a solver's angles with every nuisance at its measured value,
// the one measure in which the solvers, minimising different objectives, compare.
#ifndef BORESIGHT_BA_CALIB_RESIDUALS_AT_H_
#define BORESIGHT_BA_CALIB_RESIDUALS_AT_H_

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "ba/calib/calibration_result.h"
#include "ba/calib/sightings.h"

namespace boresight {

// Every observation of a control point (at its catalogue position) and of each point
// k with start_m[k] (ECEF, m; empty list: control points only), at the model. An
// observation whose point is behind the camera is left out.
std::vector<ObservationResidual> ResidualsAtModel(
    const CalibrationData& data,
    const std::vector<std::optional<Eigen::Vector3d>>& start_m);

// The control sightings at `cameras`' theta and focal length (a camera without an entry
// at theta 0 and its model focal), poses and markers as measured; none (nullopt) when
// a camera's solution is not one constant theta with the model interior and clock
// (a theta model, estimated interior orientation or clock offset change the prediction
// beyond theta and focal, so the figure would not be the solution's).
std::optional<std::vector<ObservationResidual>> ResidualsAtAngles(
    const CalibrationData& data, const std::vector<CameraCalibration>& cameras);

// sum (|residual| / sigma_px)^2 over the residuals not marked outlier.
double PixelChiSquare(const std::vector<ObservationResidual>& residuals);

}  // namespace boresight

#endif  // BORESIGHT_BA_CALIB_RESIDUALS_AT_H_
