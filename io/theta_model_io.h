// The outputs of a time-varying boresight (FLIGHT-DATA.md "Boresight that changes over
// time"), from calibrate and adjust:
// - theta_model.csv: each camera's terms with their sds (theta0 and the orbital terms
//   arcsec, the rate arcsec per day), and extra_t0_utc / extra_t_last_utc, the epochs the
//   model's days count from and its data end at (georef needs t0 to apply the model to
//   another set; the spec's reader ignores extra_ columns);
// - theta_model_covariance.csv: the full covariance of [theta0; terms] per camera
//   (camera_id, term_a, axis_a, term_b, axis_b, covariance; arcsec^2, a rate index
//   arcsec per day), which georef carries into the objects' sds: the sds alone would
//   drop the strong theta0-rate correlation;
// - theta_per_image.csv: the model at each exposure with its sd propagated from the
//   covariance (sd_i^2 = diag(B_i Sigma B_i^T), B_i = [I, basis_1 I, ...]).
#ifndef BORESIGHT_IO_THETA_MODEL_IO_H_
#define BORESIGHT_IO_THETA_MODEL_IO_H_

#include <Eigen/Core>
#include <string>
#include <vector>

#include "ba/calib/calibration_result.h"
#include "ba/model/image_set.h"
#include "ba/model/orbit_phase.h"
#include "ba/model/theta_model.h"

namespace boresight::io {

// Camera `cal`'s theta at an exposure of orbit phase `phase` (rad) and its covariance
// (rad^2; left unset without the terms' covariance).
Eigen::Vector3d ThetaAtPhase(const OrbitPhase& phase, const ThetaModel& model,
                             const CameraCalibration& cal, Eigen::Matrix3d* covariance);

// The three files into directory `dir`, for the cameras of `result` and its model and
// epochs (result.theta_model, theta_t0, theta_span_days: RecordThetaModel); phases per
// image of `set`, their days from theta_t0.
bool WriteThetaModelFiles(const ImageSet& set, const std::vector<OrbitPhase>& phases,
                          const CalibrationResult& result, const std::string& dir,
                          std::string* error);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_THETA_MODEL_IO_H_
