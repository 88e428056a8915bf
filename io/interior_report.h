// The interior-orientation section of calibrate's report.md: per camera with interior
// orientation, the table of its parameters (camera.csv value, prior sd, the ceres
// estimate with its sd, the error against a simulated truth) and the correlation matrix
// of theta with the estimated interior parameters, with the pairs the data cannot tell
// apart named (ba/calib/interior_correlation.h). Empty for a set of pinhole cameras, so
// their reports stay as they were.
#ifndef BORESIGHT_IO_INTERIOR_REPORT_H_
#define BORESIGHT_IO_INTERIOR_REPORT_H_

#include <string>

#include "ba/calib/calibrate.h"
#include "ba/model/image_set.h"

namespace boresight::io {

std::string InteriorReportMarkdown(const ImageSet& set, const CalibrationRun& run);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_INTERIOR_REPORT_H_
