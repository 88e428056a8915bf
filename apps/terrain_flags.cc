// One reader per terrain format, one in-memory terrain for both.
#include "apps/terrain_flags.h"

#include <utility>

#include "io/dem_io.h"
#include "io/terrain_io.h"

DEFINE_string(dem_vertical, "",
              "with dem:FILE whose raster states no vertical reference system: its "
              "heights are ellipsoid (WGS 84 ellipsoidal) | egm96 (orthometric, EGM96 "
              "geoid, EPSG:5773); empty: such a raster is refused");
DEFINE_double(dem_sigma_m, 1.0,
              "with dem:FILE: sd of the DEM's heights, m (> 0), the height prior of a "
              "point located on it (it enters the point's covariance)");

namespace boresight::app {

bool ParseTerrainInput(const std::string& text, TerrainInput* input) {
  for (const auto& [prefix, kind] :
       {std::pair{std::string("terrain:"), TerrainInput::Kind::kGrid},
        std::pair{std::string("dem:"), TerrainInput::Kind::kDem}})
    if (text.rfind(prefix, 0) == 0 && text.size() > prefix.size()) {
      input->kind = kind;
      input->path = text.substr(prefix.size());
      return true;
    }
  return false;
}

bool DemVerticalFlagValid(std::string* why) {
  io::DemVertical v;
  if (io::ParseDemVertical(FLAGS_dem_vertical, &v)) return true;
  *why = "--dem_vertical: expected ellipsoid|egm96 (or empty), found '" +
         FLAGS_dem_vertical + "'";
  return false;
}

bool ReadTerrainInput(const TerrainInput& input, TerrainGrid* grid, std::string* error) {
  switch (input.kind) {
    case TerrainInput::Kind::kNone:
      return true;
    case TerrainInput::Kind::kGrid:
      return io::ReadTerrainGrid(input.path, grid, error);
    case TerrainInput::Kind::kDem: {
      io::DemVertical vertical = io::DemVertical::kUnstated;
      io::ParseDemVertical(FLAGS_dem_vertical, &vertical);
      return io::ReadDem(input.path, vertical, grid, error);
    }
  }
  return false;
}

}  // namespace boresight::app
