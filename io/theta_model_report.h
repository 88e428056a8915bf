// The report.md section of a time-varying boresight (ba/model/theta_model.h): the
// ceres solver's terms with their sds (and their errors against truth/theta_model.csv of
// a simulated set), what the data alone tell of each term, and the nested models'
// likelihood-ratio test with the model it supports.
#ifndef BORESIGHT_IO_THETA_MODEL_REPORT_H_
#define BORESIGHT_IO_THETA_MODEL_REPORT_H_

#include <string>
#include <vector>

#include "ba/calib/calibrate.h"

namespace boresight::io {

// Empty for a constant theta (the report as before the model existed).
// plot_lines: the lines naming the plots (io/theta_model_plot.h), listed at the end.
std::string ThetaModelReportMarkdown(const CalibrationData& data,
                                     const CalibrateOptions& options,
                                     const CalibrationRun& run,
                                     const std::vector<std::string>& plot_lines = {});

// adjust's section for a theta model (r.theta_model): the terms with their sds and,
// for a simulated set, their errors. Empty for a constant theta.
std::string AdjustThetaModelSection(const ImageSet& set, const CalibrationResult& r);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_THETA_MODEL_REPORT_H_
