// report.md of `georef`: the calibration applied and whether its covariance was
// propagated, the method and height source, per point the position, accuracy (ENU sd,
// CE90, LE90), images, convergence angle and height used, near-parallel and other
// warnings, check-point errors and their RMSE / CE90 / LE90, and (when the set has
// truth/) the error of every located point.
#ifndef BORESIGHT_IO_GEOREF_REPORT_H_
#define BORESIGHT_IO_GEOREF_REPORT_H_

#include <string>

#include "ba/georef/georef.h"

namespace boresight::io {

// A Markdown table of located points (shared with the adjust report).
std::string LocatedPointsTable(const ImageSet& set,
                               const std::vector<LocatedPoint>& points);
// "Check points" section: per point E/N/U errors, then RMSE, CE90, LE90 over them.
std::string CheckPointsSection(const ImageSet& set,
                               const std::vector<LocatedPoint>& points,
                               const CheckPointStats& stats);
// Errors against truth/ (when present): largest and RMS 3-D error over located objects.
std::string TruthSection(const ImageSet& set, const std::vector<LocatedPoint>& points);

std::string GeorefReportMarkdown(const std::string& dataset,
                                 const std::string& calibration, const ImageSet& set,
                                 const GeorefOptions& options,
                                 const GeorefResult& result);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_GEOREF_REPORT_H_
