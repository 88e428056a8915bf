// The terrain of --height_source (georef) and --objects_height (adjust): `terrain:FILE`
// (the own lat_deg,lon_deg,h_m grid, io/terrain_io.h) or `dem:FILE` (any raster GDAL
// opens, io/dem_io.h) with --dem_vertical and --dem_sigma_m. Both become the one
// TerrainGrid of ba/georef; the file is read as data (exit 1), after the flags (exit 2).
#ifndef BORESIGHT_APPS_TERRAIN_FLAGS_H_
#define BORESIGHT_APPS_TERRAIN_FLAGS_H_

#include <gflags/gflags.h>

#include <string>

#include "ba/georef/terrain.h"

DECLARE_string(dem_vertical);
DECLARE_double(dem_sigma_m);

namespace boresight::app {

struct TerrainInput {
  enum class Kind { kNone, kGrid, kDem } kind = Kind::kNone;
  std::string path;
};

// "terrain:FILE" or "dem:FILE" (a non-empty FILE) into *input; false for anything else
// (the caller tries its other values first). Checks --dem_vertical for a DEM.
bool ParseTerrainInput(const std::string& text, TerrainInput* input);
// Whether --dem_vertical holds one of its values; *why names it otherwise.
bool DemVerticalFlagValid(std::string* why);

// Reads the terrain (nothing for kNone). Errors name the file.
bool ReadTerrainInput(const TerrainInput& input, TerrainGrid* grid, std::string* error);

}  // namespace boresight::app

#endif  // BORESIGHT_APPS_TERRAIN_FLAGS_H_
