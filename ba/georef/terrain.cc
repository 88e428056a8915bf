// Bilinear interpolation on the grid; a point exactly on the northern or eastern edge
// uses the last cell, so the whole closed rectangle is inside.
#include "ba/georef/terrain.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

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
  double north = lat_rad, east = lon_rad, zero_height_m = 0.0;
  if (frame != nullptr &&
      !frame->FromGeodetic(lat_rad, lon_rad, &north, &east, &zero_height_m, error))
    return false;
  const double u = (north - lat0_rad) / dlat_rad;
  const double v = (east - lon0_rad) / dlon_rad;
  char buf[512];
  // A relative slack of 1e-9 cell lets a node read back exactly through degrees.
  if (!(u >= -1e-9 && u <= n_lat - 1 + 1e-9 && v >= -1e-9 && v <= n_lon - 1 + 1e-9)) {
    if (frame == nullptr)
      std::snprintf(
          buf, sizeof(buf),
          "point at lat %.6f, lon %.6f deg is outside the terrain grid (lat %.6f to "
          "%.6f, lon %.6f to %.6f deg)",
          lat_rad * kRadToDeg, lon_rad * kRadToDeg, lat0_rad * kRadToDeg,
          (lat0_rad + (n_lat - 1) * dlat_rad) * kRadToDeg, lon0_rad * kRadToDeg,
          (lon0_rad + (n_lon - 1) * dlon_rad) * kRadToDeg);
    else
      std::snprintf(buf, sizeof(buf),
                    "point at lat %.6f, lon %.6f deg: expected it on the DEM %s (posts x "
                    "%.6f to %.6f, y %.6f to %.6f), found x %.6f, y %.6f, off the raster",
                    lat_rad * kRadToDeg, lon_rad * kRadToDeg, name.c_str(), lon0_rad,
                    lon0_rad + (n_lon - 1) * dlon_rad, lat0_rad,
                    lat0_rad + (n_lat - 1) * dlat_rad, east, north);
    *error = buf;
    return false;
  }
  const int i = std::clamp(static_cast<int>(std::floor(u)), 0, n_lat - 2);
  const int j = std::clamp(static_cast<int>(std::floor(v)), 0, n_lon - 2);
  const double fu = std::clamp(u - i, 0.0, 1.0), fv = std::clamp(v - j, 0.0, 1.0);
  auto h = [&](int a, int b) { return heights_m[static_cast<size_t>(a) * n_lon + b]; };
  // A post with no height is named when it carries weight; one of zero weight (the
  // point on the far edge of its cell) does not matter.
  for (const auto& [a, b, w] : {std::tuple{i, j, (1 - fu) * (1 - fv)},
                                {i, j + 1, (1 - fu) * fv},
                                {i + 1, j, fu * (1 - fv)},
                                {i + 1, j + 1, fu * fv}})
    if (w > 0.0 && std::isnan(h(a, b))) {
      std::snprintf(buf, sizeof(buf),
                    "point at lat %.6f, lon %.6f deg: expected heights at the posts of its "
                    "cell of the %s%s, found no data at post x %.6f, y %.6f",
                    lat_rad * kRadToDeg, lon_rad * kRadToDeg,
                    frame != nullptr ? "DEM " : "terrain grid", name.c_str(),
                    lon0_rad + b * dlon_rad, lat0_rad + a * dlat_rad);
      *error = buf;
      return false;
    }
  // The posts of zero weight left with no height count as 0 (0 * NaN would be NaN).
  auto g = [&](int a, int b) { return std::isnan(h(a, b)) ? 0.0 : h(a, b); };
  *height_m = (1 - fu) * ((1 - fv) * g(i, j) + fv * g(i, j + 1)) +
              fu * ((1 - fv) * g(i + 1, j) + fv * g(i + 1, j + 1));
  if (frame != nullptr) *height_m += zero_height_m;
  return true;
}

}  // namespace boresight
