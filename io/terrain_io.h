// The terrain grid file (plain text, CSV like the image-set files): a header
// `lat_deg,lon_deg,h_m` (any order, `extra_*` ignored, `#` comments and blank lines
// skipped) and one row per node of a regular latitude/longitude grid: WGS 84 geodetic
// latitude and longitude in degrees and the ellipsoidal height in metres. Every node of
// the rectangle must be present exactly once, rows in any order; the spacing in each
// axis must be constant (to 1e-9 deg). Heights are interpolated bilinearly; a point
// outside the rectangle is an error. Example: tests/data/terrain/flat40.csv.
#ifndef BORESIGHT_IO_TERRAIN_IO_H_
#define BORESIGHT_IO_TERRAIN_IO_H_

#include <string>

#include "ba/georef/terrain.h"

namespace boresight::io {

// Errors: "path:line: expected ..., found ..." (or "path: expected ..." for the grid).
bool ReadTerrainGrid(const std::string& path, TerrainGrid* grid, std::string* error);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_TERRAIN_IO_H_
