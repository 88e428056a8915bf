// The outputs of a time-varying boresight (FLIGHT-DATA.md "Boresight that changes over
// time"): theta_model.csv, the ceres solver's terms per camera with their sds (theta0
// and the orbital terms arcsec, the rate arcsec per day), and theta_per_image.csv, the
// model evaluated at each exposure with its sd propagated from the terms' covariance
// (sd_i^2 = diag(B_i Sigma B_i^T), B_i = [I, basis_1 I, ...]).
#ifndef BORESIGHT_IO_THETA_MODEL_IO_H_
#define BORESIGHT_IO_THETA_MODEL_IO_H_

#include <Eigen/Core>
#include <string>

#include "ba/calib/calibrate.h"
#include "ba/model/image_set.h"

namespace boresight::io {

// Camera `cal`'s theta at image i (rad) and its covariance (rad^2; none without the
// terms' covariance).
Eigen::Vector3d ThetaAtImage(const CalibrationData& data, const ThetaModel& model,
                             const CameraCalibration& cal, int image,
                             Eigen::Matrix3d* covariance);

bool WriteThetaModelCsv(const ImageSet& set, const CalibrationResult& result,
                        const ThetaModel& model, const std::string& path,
                        std::string* error);

// Every image of a camera in `result`, in images.csv order; u_deg empty where the image
// has no argument of latitude (a drift model needs none).
bool WriteThetaPerImageCsv(const CalibrationData& data, const CalibrationResult& result,
                           const ThetaModel& model, const std::string& path,
                           std::string* error);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_THETA_MODEL_IO_H_
