// objects.gpkg of georef and adjust (FLIGHT-DATA.md "Outputs for the next tools"),
// written by GDAL/OGR's GeoPackage driver: the layer `objects` (points: id, role, lat,
// lon, h (WGS 84, deg and m), sd_e, sd_n, sd_u, ce90, le90 (m), n_images),
// `error_ellipses_95` (each located point's horizontal 95 % ellipse), `check_errors_xN`
// (lines from each check point's catalogue position to its located one, magnified N
// times) and `footprints` (each image's four located sensor corners). Geometry in
// EPSG:4326 (lon/lat, points with their ellipsoidal height as z), or in the set's
// crs.txt system (transformed by OGR/PROJ from EPSG:4979; z its height).
#ifndef BORESIGHT_IO_OBJECTS_GPKG_H_
#define BORESIGHT_IO_OBJECTS_GPKG_H_

#include <array>
#include <string>
#include <vector>

#include "ba/georef/georef.h"

namespace boresight::io {

struct FootprintRecord {
  int image = -1;
  std::array<Geodetic, 4> corners;
  std::string surface;  // "terrain" or "ellipsoid"
};

// The check errors' magnification: the largest 1-2-5 number that draws the longest
// horizontal check error at most a tenth of the extent (bounding-box diagonal, 1 km at
// least) of the located points; 1 when no check point was located or the errors are
// already that long.
double CheckErrorScale(const std::vector<LocatedPoint>& points);
// "check_errors_x1000" for 1000 (the magnification as an integer).
std::string CheckErrorLayerName(double scale);

// Writes the four layers to the new file `path`. `target_crs` empty: EPSG:4326; else a
// system OGR reads (crs.txt's line). Errors "path: expected ..., found <GDAL's words>".
bool WriteObjectsGpkg(const std::string& path, const ImageSet& set,
                      const std::vector<LocatedPoint>& points,
                      const std::vector<FootprintRecord>& footprints,
                      const std::string& target_crs, std::string* error);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_OBJECTS_GPKG_H_
