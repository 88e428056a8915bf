// A terrain model: heights on a regular grid of posts, bilinearly interpolated, as
// ellipsoidal heights (WGS 84, m). Posts are row-major by the north axis then the east
// axis, starting at the south-west corner. Without a frame the axes are latitude and
// longitude (radians; the own file format, degrees, is io/terrain_io.h); with one they
// are a raster's own y and x (a DEM in its reference system, io/dem_io.h), mapped by the
// frame, which ba/ sees only through this interface. A NaN height is a no-data post.
#ifndef BORESIGHT_BA_GEOREF_TERRAIN_H_
#define BORESIGHT_BA_GEOREF_TERRAIN_H_

#include <memory>
#include <string>
#include <vector>

namespace boresight {

// The reference system of a raster's posts.
class TerrainFrame {
 public:
  virtual ~TerrainFrame() = default;
  // The raster's axes (north = y, east = x, in its units) at geodetic (lat, lon), and
  // the ellipsoidal height of the raster's height 0 there (the geoid undulation for
  // orthometric heights, 0 for ellipsoidal ones). False with *error when the system
  // cannot take the point.
  virtual bool FromGeodetic(double lat_rad, double lon_rad, double* north, double* east,
                            double* zero_height_m, std::string* error) const = 0;
};

struct TerrainGrid {
  // Without `frame` radians of latitude / longitude; with it the raster's y / x units.
  double lat0_rad = 0.0;          // north axis value of the southern row of posts
  double lon0_rad = 0.0;          // east axis value of the western column of posts
  double dlat_rad = 0.0;          // post spacing along the north axis (> 0)
  double dlon_rad = 0.0;          // post spacing along the east axis (> 0)
  int n_lat = 0;                  // rows (>= 2)
  int n_lon = 0;                  // columns (>= 2)
  std::vector<double> heights_m;  // n_lat * n_lon, index i_lat * n_lon + i_lon; NaN: none
  std::shared_ptr<const TerrainFrame> frame;  // null: the axes are latitude / longitude
  std::string name;  // a DEM's path, named in HeightAt's errors (with a frame)

  bool IsValid(std::string* why) const;

  // Bilinear height at (lat, lon). False with *error ("outside the terrain grid ...",
  // "off the DEM ...", "on a no-data post ...") when the point is not inside the grid's
  // rectangle (edges included) or a post it needs has no height.
  bool HeightAt(double lat_rad, double lon_rad, double* height_m,
                std::string* error) const;
};

}  // namespace boresight

#endif  // BORESIGHT_BA_GEOREF_TERRAIN_H_
