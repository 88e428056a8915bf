// crs.txt of an image set (FLIGHT-DATA.md "Coordinates in other reference systems"):
// one line naming the system of points.csv's x_crs, y_crs, h_crs as PROJ reads it (an
// EPSG code such as "EPSG:32636+5773", a PROJ string or one-line WKT); a final line end
// is allowed, nothing else beside the line.
#ifndef BORESIGHT_IO_CRS_IO_H_
#define BORESIGHT_IO_CRS_IO_H_

#include <memory>
#include <string>

#include "io/crs_transform.h"

namespace boresight::io {

// The definition as written and its transformation to WGS 84. Errors "path:line:
// expected ..., found ..." (a system PROJ cannot parse, a grid it cannot find: named).
bool ReadCrsFile(const std::string& path, std::string* definition,
                 std::unique_ptr<CrsTransform>* crs, std::string* error);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_CRS_IO_H_
