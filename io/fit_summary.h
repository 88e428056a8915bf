// The lines of a report that say how a least-squares solution fits its sigmas: sigma0
// with its 95 % chi-square interval, and whether the reported covariance is scaled by
// sigma0^2 (--scale_covariance_by_sigma0) and by what. calibrate and adjust say them
// in the same words.
#ifndef BORESIGHT_IO_FIT_SUMMARY_H_
#define BORESIGHT_IO_FIT_SUMMARY_H_

#include <string>

#include "ba/calib/calibration_result.h"

namespace boresight::io {

// Under the hypothesis that the stated sigmas are right, dof sigma0^2 ~ chi2(dof): the
// central 95 % interval of sigma0 [sqrt(q(0.025) / dof), sqrt(q(0.975) / dof)], and
// the 95 % confidence interval of the factor the sigmas are off by, sigma0 divided by
// the interval's ends in reverse. dof >= 1.
struct Sigma0Interval {
  double expected_lo = 0.0, expected_hi = 0.0;  // where sigma0 falls if sigmas are right
  double factor_lo = 0.0, factor_hi = 0.0;      // the true / stated sigma ratio
};
Sigma0Interval Sigma0IntervalOf(double sigma0, int degrees_of_freedom);

// "- a-posteriori sigma0 = ... (95 % ...)" with its test, or the no-redundancy line;
// one Markdown list item ending in a newline.
std::string Sigma0Line(const CalibrationResult& result);

// One Markdown list item on the covariance's scale: scaled by sigma0^2 (and by what),
// or of the stated sigmas (and what the scaling would multiply the sds by).
std::string CovarianceScaleLine(const CalibrationResult& result);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_FIT_SUMMARY_H_
