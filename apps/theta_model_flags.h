// --theta_model_csv (georef, rpc): calibrate's theta_model.csv, so that a time-varying
// boresight is applied at each image (with theta_model_covariance.csv beside it, its
// uncertainty too) instead of calibration.csv's theta0 as a constant.
#ifndef BORESIGHT_APPS_THETA_MODEL_FLAGS_H_
#define BORESIGHT_APPS_THETA_MODEL_FLAGS_H_

#include <gflags/gflags.h>

#include <string>
#include <vector>

#include "ba/georef/line_of_sight.h"
#include "ba/model/image_set.h"

DECLARE_string(theta_model_csv);

namespace boresight::app {

// With --theta_model_csv, reads the model into `calibration` (io/theta_model_read.h).
// Without it, a theta_model.csv beside `calibration_path` gets a warning: that
// calibration has a model which this run would not apply. False with *error (bad data).
// `said` (optional) gets a copy of the warnings added, for stderr.
bool ApplyThetaModelFlag(const ImageSet& set, const std::string& calibration_path,
                         std::vector<CameraCalibrationInput>* calibration,
                         std::vector<std::string>* warnings, std::string* error,
                         std::vector<std::string>* said = nullptr);

}  // namespace boresight::app

#endif  // BORESIGHT_APPS_THETA_MODEL_FLAGS_H_
