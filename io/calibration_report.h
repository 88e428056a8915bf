// report.md of `calibrate`: what was solved and with which options and assumptions, the
// observability check, each solver's angles with their uncertainty (arcsec), the
// Ceres adjustment's statistics (sigma0 and its chi-square test), pixel residuals, the
// error against the truth when the set has truth/, and every warning.
// `interior_plot_lines`: per camera, the line pointing to its interior-orientation plots
// (io/interior_plot.h WriteInteriorPlots), or empty. `residual_plot_line`: the line
// naming the per-image residual plots (io/residual_vector_plot.h), `angles_plot_line`
// the one naming each solver's angles plot (io/calibration_plot.h); empty: none.
#ifndef BORESIGHT_IO_CALIBRATION_REPORT_H_
#define BORESIGHT_IO_CALIBRATION_REPORT_H_

#include <string>
#include <vector>

#include "ba/calib/calibrate.h"
#include "ba/calib/sightings.h"

namespace boresight::io {

std::string CalibrationReportMarkdown(
    const std::string& dataset, const CalibrationData& data,
    const CalibrateOptions& options, const CalibrationRun& run,
    const std::vector<std::string>& interior_plot_lines = {},
    const std::vector<std::string>& theta_plot_lines = {},
    const std::string& residual_plot_line = "", const std::string& angles_plot_line = "");

// The run's warnings as calibrate says them on stderr and report.md lists them: the fit
// failures first (io/fit_warnings.h: not converged, chi-square, a sigma0 far from 1,
// rejected observations; each solver's behind its name), then the run's findings and the
// solvers' other warnings.
std::vector<std::string> CalibrationWarnings(const CalibrationRun& run);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_CALIBRATION_REPORT_H_
