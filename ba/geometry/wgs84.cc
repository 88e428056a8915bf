// GeographicLib::Geocentric::WGS84() works in degrees: the conversion happens here only.
#include "ba/geometry/wgs84.h"

#include <GeographicLib/Geocentric.hpp>

#include <cmath>

namespace boresight {
namespace {
constexpr double kRadToDeg = 180.0 / M_PI;
constexpr double kDegToRad = M_PI / 180.0;
}  // namespace

Eigen::Vector3d EcefFromGeodetic(const Geodetic& g) {
  Eigen::Vector3d x;
  GeographicLib::Geocentric::WGS84().Forward(g.lat_rad * kRadToDeg, g.lon_rad * kRadToDeg,
                                             g.h_m, x.x(), x.y(), x.z());
  return x;
}

Geodetic GeodeticFromEcef(const Eigen::Vector3d& ecef) {
  double lat_deg, lon_deg, h;
  GeographicLib::Geocentric::WGS84().Reverse(ecef.x(), ecef.y(), ecef.z(), lat_deg,
                                             lon_deg, h);
  return Geodetic{lat_deg * kDegToRad, lon_deg * kDegToRad, h};
}

Eigen::Matrix3d EcefFromEnu(double lat_rad, double lon_rad) {
  const double sl = std::sin(lat_rad), cl = std::cos(lat_rad);
  const double so = std::sin(lon_rad), co = std::cos(lon_rad);
  Eigen::Matrix3d m;
  m.col(0) << -so, co, 0.0;                 // east
  m.col(1) << -sl * co, -sl * so, cl;       // north
  m.col(2) << cl * co, cl * so, sl;         // up
  return m;
}

double GeodeticHeight(const Eigen::Vector3d& ecef) { return GeodeticFromEcef(ecef).h_m; }

}  // namespace boresight
