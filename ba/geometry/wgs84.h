// WGS 84 through GeographicLib: geodetic <-> Earth-fixed Cartesian (ITRS ~ WGS 84, m),
// the local east-north-up basis and the geodetic height of a point. Radians inside;
// degrees only where GeographicLib wants them, in wgs84.cc.
#ifndef BORESIGHT_BA_GEOMETRY_WGS84_H_
#define BORESIGHT_BA_GEOMETRY_WGS84_H_

#include <Eigen/Core>

namespace boresight {

// Geodetic coordinates: latitude in [-pi/2, pi/2], longitude in (-pi, pi] (rad),
// height above the ellipsoid (m).
struct Geodetic {
  double lat_rad = 0.0;
  double lon_rad = 0.0;
  double h_m = 0.0;
};

constexpr double kWgs84A = 6378137.0;                  // semi-major axis, m
constexpr double kWgs84F = 1.0 / 298.257223563;        // flattening
constexpr double kWgs84B = kWgs84A * (1.0 - kWgs84F);  // semi-minor axis, m

// Forward: geodetic -> ECEF (m).
Eigen::Vector3d EcefFromGeodetic(const Geodetic& geodetic);

// Reverse: ECEF (m) -> geodetic. Exact to ~1e-9 m anywhere (GeographicLib).
Geodetic GeodeticFromEcef(const Eigen::Vector3d& ecef);

// Columns: the east, north and up unit vectors at (lat, lon), in ECEF.
// v_ecef = EcefFromEnu(...) * v_enu.
Eigen::Matrix3d EcefFromEnu(double lat_rad, double lon_rad);

// Geodetic height (m) of an ECEF point; its gradient with respect to the point is the
// up vector at the point's geodetic latitude and longitude (the ellipsoid normal).
double GeodeticHeight(const Eigen::Vector3d& ecef);

}  // namespace boresight

#endif  // BORESIGHT_BA_GEOMETRY_WGS84_H_
