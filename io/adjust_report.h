// report.md of `adjust`: the joint problem (what was estimated, solver, size), the
// boresight angles with their sd, the adjustment statistics, the points with their
// accuracy, check-point errors, and the comparison with calibrate-then-georef on the
// same set (angles and object positions side by side).
#ifndef BORESIGHT_IO_ADJUST_REPORT_H_
#define BORESIGHT_IO_ADJUST_REPORT_H_

#include <string>
#include <vector>

#include "ba/georef/adjust.h"
#include "ba/georef/two_step.h"

namespace boresight::io {

// two_step: the calibrate-then-georef comparison, or nullptr when it was not run.
std::string AdjustReportMarkdown(const std::string& dataset, const ImageSet& set,
                                 const AdjustOptions& options, const AdjustResult& result,
                                 const TwoStepComparison* two_step);

// One line of where the time went (solve, per iteration, linear solver, Jacobians,
// covariance), for stdout: timings differ run to run, so they stay out of report.md.
std::string AdjustTimingLine(const AdjustResult& result);

// The adjustment's warnings as adjust says them on stderr and report.md lists them: the
// fit failures first (io/fit_warnings.h), with a sigma0 far from 1 added, then the rest.
std::vector<std::string> AdjustWarnings(const AdjustResult& result);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_ADJUST_REPORT_H_
