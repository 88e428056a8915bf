// GDAL's and PROJ's own command-line tools (cs2cs, gdal_translate) as the independent
// client of the tests of reference systems and DEMs: coordinates converted by cs2cs,
// rasters written by GDAL inside the test (no committed binaries).
#ifndef BORESIGHT_TESTS_IO_GIS_TOOLS_H_
#define BORESIGHT_TESTS_IO_GIS_TOOLS_H_

#include <array>
#include <string>
#include <vector>

namespace boresight::io::testing {

using Triple = std::array<double, 3>;

// Runs `command` through /bin/sh; its stdout. A non-zero exit is a test failure.
std::string RunTool(const std::string& command);

// cs2cs -f %.9f FROM TO on the rows (each system's own axis order: EPSG:4979 is
// lat, lon, h; a UTM system easting, northing, h).
std::vector<Triple> Cs2cs(const std::string& from, const std::string& to,
                          const std::vector<Triple>& rows);

// Copies the set `wgs84_dir` to `dest` with its points.csv in `crs` (x_crs, y_crs,
// h_crs by cs2cs from EPSG:4979, GIS order: easting first) and crs.txt holding `crs`.
void MakeCrsTwin(const std::string& wgs84_dir, const std::string& crs,
                 const std::string& dest);

}  // namespace boresight::io::testing

#endif  // BORESIGHT_TESTS_IO_GIS_TOOLS_H_
