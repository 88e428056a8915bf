// A camera's estimated blocks read back from a solved problem of the core: the one
// order in which calibrate and adjust request their covariance (theta, df, the interior
// block when estimated, dt when estimated) and the CameraCalibration made from it.
#ifndef BORESIGHT_BA_CALIB_CAMERA_RECORD_H_
#define BORESIGHT_BA_CALIB_CAMERA_RECORD_H_

#include <Eigen/Core>
#include <cstddef>

#include "ba/calib/calibration_result.h"
#include "ba/estimation/covariance.h"
#include "ba/estimation/estimation_problem.h"
#include "ba/model/exposure.h"
#include "ba/model/image_set.h"
#include "ba/model/theta_model.h"

namespace boresight {

// Appends camera c's blocks to `request` in the order CameraRecordOf reads them.
void RequestCameraBlocks(EstimationProblem* p, int c, CovarianceRequest* request);

// Camera c's calibration at the problem's values, its covariances from `covariance`
// (none: without sds) starting at request slot *slot, which advances past them.
CameraCalibration CameraRecordOf(const ImageSet& set, const EstimationProblem& p, int c,
                                 const Eigen::Vector3i& held,
                                 const CovarianceResult* covariance, size_t* slot);

// Records a theta model in `result`: the model and its epochs from the exposures (t0 the
// earliest, the span to the latest). Nothing for a constant theta.
void RecordThetaModel(const ThetaModel& model, const std::vector<Exposure>& exposures,
                      CalibrationResult* result);

}  // namespace boresight

#endif  // BORESIGHT_BA_CALIB_CAMERA_RECORD_H_
