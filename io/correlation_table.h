// The correlation matrix of each camera's estimated parameters after the adjustment,
// as a bundle report gives it: from the joint covariance of theta0, df, the estimated
// interior parameters and dt (CameraCalibration::parameter_covariance, all nuisance
// marginalised), each parameter's sd beside it in its report unit.
#ifndef BORESIGHT_IO_CORRELATION_TABLE_H_
#define BORESIGHT_IO_CORRELATION_TABLE_H_

#include <Eigen/Core>
#include <string>

#include "ba/calib/calibration_result.h"
#include "ba/model/image_set.h"

namespace boresight::io {

// rho_ab = C_ab / sqrt(C_aa C_bb); 0 off the diagonal (and 1 on it) where a variance
// is not positive.
Eigen::MatrixXd CorrelationOf(const Eigen::MatrixXd& covariance);

// A "### Correlations" block per camera of `result` with a joint covariance; "" when
// none has one. The sds are in arcsec (t1..t3), ppm (df), px (cx, cy), unitless
// (k1..p2) and ms (dt).
std::string ParameterCorrelationMarkdown(const ImageSet& set,
                                         const CalibrationResult& result);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_CORRELATION_TABLE_H_
