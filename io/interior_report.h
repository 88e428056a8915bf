// The interior-orientation section of calibrate's report.md: per camera with interior
// orientation, the table of its parameters (camera.csv value, prior sd, the ceres
// estimate with its sd, the error against a simulated truth) and the correlation matrix
// of theta with the estimated interior parameters, with the pairs the data cannot tell
// apart named (ba/calib/interior_correlation.h), and the line pointing to its plots
// (io/interior_plot.h) when they were written. Empty for a set of pinhole cameras, so
// their reports stay as they were.
#ifndef BORESIGHT_IO_INTERIOR_REPORT_H_
#define BORESIGHT_IO_INTERIOR_REPORT_H_

#include <string>
#include <vector>

#include "ba/calib/calibrate.h"
#include "ba/model/image_set.h"

namespace boresight::io {

// `plot_lines`: per camera, the Markdown line naming its plots (WriteInteriorPlots), or
// empty (none written; a camera beyond the list has none).
std::string InteriorReportMarkdown(const ImageSet& set, const CalibrationRun& run,
                                   const std::vector<std::string>& plot_lines = {});

}  // namespace boresight::io

#endif  // BORESIGHT_IO_INTERIOR_REPORT_H_
