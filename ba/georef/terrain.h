// A terrain model: ellipsoidal heights (WGS 84, m) on a regular latitude/longitude grid,
// bilinearly interpolated. Nodes are row-major by latitude then longitude, starting at
// the south-west corner. Radians inside; the file format (degrees) is io/terrain_io.h.
#ifndef BORESIGHT_BA_GEOREF_TERRAIN_H_
#define BORESIGHT_BA_GEOREF_TERRAIN_H_

#include <string>
#include <vector>

namespace boresight {

struct TerrainGrid {
  double lat0_rad = 0.0;          // latitude of the southern row of nodes
  double lon0_rad = 0.0;          // longitude of the western column of nodes
  double dlat_rad = 0.0;          // node spacing in latitude (> 0)
  double dlon_rad = 0.0;          // node spacing in longitude (> 0)
  int n_lat = 0;                  // rows (>= 2)
  int n_lon = 0;                  // columns (>= 2)
  std::vector<double> heights_m;  // n_lat * n_lon, index i_lat * n_lon + i_lon

  bool IsValid(std::string* why) const;

  // Bilinear height at (lat, lon). False with *error ("outside the terrain grid ...")
  // when the point is not inside the grid's rectangle (edges included).
  bool HeightAt(double lat_rad, double lon_rad, double* height_m,
                std::string* error) const;
};

}  // namespace boresight

#endif  // BORESIGHT_BA_GEOREF_TERRAIN_H_
