// A DEM as a terrain (FLIGHT-DATA.md "Outputs for the next tools", --height_source=
// dem:FILE): band 1 of any raster GDAL opens (GeoTIFF, ASCII grid, ...), a north-up
// geotransform, its posts at the pixel centres, in the raster's own reference system
// (through PROJ, io/crs_transform.h), heights in its vertical system's unit (metres
// without one; a band unit other than metres is refused), ellipsoidal or orthometric as
// its vertical reference system says (`vertical` when it states none). The result is
// the one in-memory terrain of ba/georef/terrain.h with a frame: the same bilinear
// interpolation as the own grid format. Posts equal to the band's no-data value are
// no-data (named when a point needs one); a NaN post without a no-data value is refused.
// The grid's frame holds one PROJ transformation, which PROJ does not share between
// threads: one grid serves one thread at a time (georef and adjust locate serially).
#ifndef BORESIGHT_IO_DEM_IO_H_
#define BORESIGHT_IO_DEM_IO_H_

#include <string>

#include "ba/georef/terrain.h"

namespace boresight::io {

// What a DEM's heights are when the raster states no vertical reference system.
enum class DemVertical {
  kUnstated,   // refuse such a raster (the height datum would be a guess)
  kEllipsoid,  // WGS 84 ellipsoidal heights (of the raster's datum)
  kEgm96,      // orthometric heights above the EGM96 geoid (EPSG:5773)
};

// "ellipsoid", "egm96" or "" (unstated); false for anything else.
bool ParseDemVertical(const std::string& text, DemVertical* vertical);

// Errors: "path: expected ..., found ..." (one line, GDAL's and PROJ's own messages
// silenced).
bool ReadDem(const std::string& path, DemVertical vertical, TerrainGrid* grid,
             std::string* error);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_DEM_IO_H_
