// A coordinate reference system PROJ knows (an EPSG code such as "EPSG:32636+5773", a
// PROJ string or WKT) and the one transformation between it and WGS 84 ellipsoidal
// coordinates (EPSG:4979), horizontal and vertical: crs.txt's points (FLIGHT-DATA.md
// "Coordinates in other reference systems") and a DEM's posts (io/dem_io.h). Axes in
// GIS order whatever the system's definition says: x = easting or longitude (deg), y =
// northing or latitude, h the system's height (ellipsoidal without a vertical part).
// A transformation that needs a grid PROJ cannot find is refused naming the grid; a
// "ballpark" one (a geoid taken as zero) is never used. PROJ_NETWORK stays off.
#ifndef BORESIGHT_IO_CRS_TRANSFORM_H_
#define BORESIGHT_IO_CRS_TRANSFORM_H_

#include <memory>
#include <string>

namespace boresight::io {

class CrsTransform {
 public:
  // The system of `definition`; with a non-empty `vertical` (e.g. "EPSG:5773") the
  // compound of its horizontal part and that vertical system (a DEM whose file states
  // no vertical reference). Null with *error (the reason, without a path: the caller
  // names its file) when PROJ cannot parse it, it is not a coordinate system, or there
  // is no transformation to WGS 84 without a missing grid.
  static std::unique_ptr<CrsTransform> Create(const std::string& definition,
                                              const std::string& vertical,
                                              std::string* error);
  ~CrsTransform();
  CrsTransform(const CrsTransform&) = delete;
  CrsTransform& operator=(const CrsTransform&) = delete;

  // (x, y, h) of the system -> WGS 84 latitude, longitude (deg) and ellipsoidal height.
  bool ToWgs84(double x, double y, double h, double* lat_deg, double* lon_deg,
               double* h_m, std::string* error) const;
  // The inverse.
  bool FromWgs84(double lat_deg, double lon_deg, double h_m, double* x, double* y,
                 double* h, std::string* error) const;

  const std::string& name() const { return name_; }    // the system's name, for reports
  bool has_vertical() const { return has_vertical_; }  // a vertical system was given
  // The vertical system's height unit ("metre", factor 1; "US survey foot", 0.3048006):
  // h in ToWgs84 / FromWgs84 is in it; "metre" for a system without a vertical part.
  const std::string& vertical_unit() const { return vertical_unit_; }
  double vertical_unit_m() const { return vertical_unit_m_; }
  // What PROJ does, e.g. "Inverse of WGS 84 to EGM96 height (1) + UTM zone 36N".
  const std::string& operation() const { return operation_; }

 private:
  struct Impl;
  explicit CrsTransform(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
  std::string name_, operation_, vertical_unit_ = "metre";
  bool has_vertical_ = false;
  double vertical_unit_m_ = 1.0;
};

}  // namespace boresight::io

#endif  // BORESIGHT_IO_CRS_TRANSFORM_H_
