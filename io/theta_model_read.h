// A calibrated theta model read back for georef and rpc (--theta_model_csv): calibrate's
// theta_model.csv (the terms of every camera of the set, theta0 first, with the epochs
// extra_t0_utc and extra_t_last_utc) and, beside it, theta_model_covariance.csv (the
// covariance of [theta0; terms], see theta_model_io.h). The model of each camera comes
// from its rows' term names (theta0, rate_per_day, cos1, sin1, ...).
#ifndef BORESIGHT_IO_THETA_MODEL_READ_H_
#define BORESIGHT_IO_THETA_MODEL_READ_H_

#include <string>
#include <vector>

#include "ba/georef/line_of_sight.h"
#include "ba/model/image_set.h"

namespace boresight::io {

// Sets theta_model of every camera of `inputs` (one per camera of `set`, as
// CalibrationInputsFromRecords made them from calibration.csv). False with
// "path:line: expected ..., found ..." when a camera of the set has no rows, its terms
// are not a model's in order, its epochs are missing or differ between rows, or its
// theta0 is not calibration.csv's theta (files of two calibrations); likewise for a
// covariance file that lacks an entry, repeats one or is not symmetric. Without a
// covariance file the model is applied without its uncertainty, said in *warnings;
// rows of cameras the set does not have are a warning too.
bool ReadThetaModelInputs(const std::string& path, const ImageSet& set,
                          std::vector<CameraCalibrationInput>* inputs,
                          std::vector<std::string>* warnings, std::string* error);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_THETA_MODEL_READ_H_
