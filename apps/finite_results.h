// Every number a command writes of a solver's result is checked finite before the
// output directory is opened: a diverged solve is one line naming the quantity (exit 1,
// nothing written), not the CSV writer's error about a row of a file in the temporary
// directory. The figures the writers leave empty (an absent covariance) are not checked.
#ifndef BORESIGHT_APPS_FINITE_RESULTS_H_
#define BORESIGHT_APPS_FINITE_RESULTS_H_

#include <string>
#include <vector>

#include "ba/calib/calibration_result.h"
#include "ba/georef/georef.h"
#include "ba/model/image_set.h"

namespace boresight::app {

// "" when every figure of `result` is finite; else "<solver>: camera 'C': expected a
// finite theta t1, found nan (the solve diverged)" for the first that is not.
std::string NonFiniteCalibration(const ImageSet& set, const CalibrationResult& result);

// The same for located points (position, geodetic, covariance, accuracy), named by id.
std::string NonFinitePoints(const ImageSet& set, const std::vector<LocatedPoint>& points);

// The same for pixel residuals, named by image and point.
std::string NonFiniteResiduals(const ImageSet& set,
                               const std::vector<ObservationResidual>& residuals);

}  // namespace boresight::app

#endif  // BORESIGHT_APPS_FINITE_RESULTS_H_
