// Bilinear interpolation on the grid; a point exactly on the northern or eastern edge
// uses the last cell, so the whole closed rectangle is inside.
#include "ba/georef/terrain.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ba/model/units.h"

namespace boresight {

bool TerrainGrid::IsValid(std::string* why) const {
  if (n_lat < 2 || n_lon < 2) {
    *why = "expected a terrain grid of at least 2 x 2 nodes, found " +
           std::to_string(n_lat) + " x " + std::to_string(n_lon);
    return false;
  }
  if (!(dlat_rad > 0.0) || !(dlon_rad > 0.0)) {
    *why = "expected positive terrain grid spacings";
    return false;
  }
  if (heights_m.size() != static_cast<size_t>(n_lat) * n_lon) {
    *why = "expected n_lat * n_lon terrain heights";
    return false;
  }
  return true;
}

bool TerrainGrid::HeightAt(double lat_rad, double lon_rad, double* height_m,
                           std::string* error) const {
  const double u = (lat_rad - lat0_rad) / dlat_rad;
  const double v = (lon_rad - lon0_rad) / dlon_rad;
  // A relative slack of 1e-9 cell lets a node read back exactly through degrees.
  if (!(u >= -1e-9 && u <= n_lat - 1 + 1e-9 && v >= -1e-9 && v <= n_lon - 1 + 1e-9)) {
    char buf[256];
    std::snprintf(
        buf, sizeof(buf),
        "point at lat %.6f, lon %.6f deg is outside the terrain grid (lat %.6f to "
        "%.6f, lon %.6f to %.6f deg)",
        lat_rad * kRadToDeg, lon_rad * kRadToDeg, lat0_rad * kRadToDeg,
        (lat0_rad + (n_lat - 1) * dlat_rad) * kRadToDeg, lon0_rad * kRadToDeg,
        (lon0_rad + (n_lon - 1) * dlon_rad) * kRadToDeg);
    *error = buf;
    return false;
  }
  const int i = std::clamp(static_cast<int>(std::floor(u)), 0, n_lat - 2);
  const int j = std::clamp(static_cast<int>(std::floor(v)), 0, n_lon - 2);
  const double fu = std::clamp(u - i, 0.0, 1.0), fv = std::clamp(v - j, 0.0, 1.0);
  auto h = [&](int a, int b) { return heights_m[static_cast<size_t>(a) * n_lon + b]; };
  *height_m = (1 - fu) * ((1 - fv) * h(i, j) + fv * h(i, j + 1)) +
              fu * ((1 - fv) * h(i + 1, j) + fv * h(i + 1, j + 1));
  return true;
}

}  // namespace boresight
