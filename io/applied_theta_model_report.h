// The report.md section of georef and rpc when they apply a calibrated theta model
// (--theta_model_csv): the model, its t0 and span, and per camera the range of theta
// over the set's images with the sd there, so a reader sees what was applied and how
// far beyond the calibration's data it reaches.
#ifndef BORESIGHT_IO_APPLIED_THETA_MODEL_REPORT_H_
#define BORESIGHT_IO_APPLIED_THETA_MODEL_REPORT_H_

#include <string>
#include <vector>

#include "ba/georef/line_of_sight.h"
#include "ba/model/image_set.h"

namespace boresight::io {

// Empty when no camera has a model. `calibration` resolved (MakeGeorefContext).
std::string AppliedThetaModelSection(
    const ImageSet& set, const std::vector<CameraCalibrationInput>& calibration,
    const std::string& theta_model_path);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_APPLIED_THETA_MODEL_REPORT_H_
