// Field groups shared by several image-set files: unit quaternions (scalar first,
// normalised on read, left bit-exact when already unit to 4 eps so round trips are
// exact), the _ie/_je choice of an attitude file's header, and geodetic
// latitude/longitude with their ranges, in degrees as in the files.
#ifndef BORESIGHT_IO_FIELD_READERS_H_
#define BORESIGHT_IO_FIELD_READERS_H_

#include <array>
#include <string>

#include <Eigen/Geometry>

#include "ba/model/telemetry.h"
#include "io/csv_table.h"

namespace boresight::io {

// Rejected when |norm - 1| > kQuaternionNormTolerance.
constexpr double kQuaternionNormTolerance = 1e-6;

// Reads columns w, x, y, z (e.g. {"qw_ek", "qx_ek", "qy_ek", "qz_ek"}).
bool ReadUnitQuaternion(const CsvRow& row, const std::array<std::string, 4>& columns,
                        Eigen::Quaterniond* q, std::string* error);

// The attitude columns of a header (images.csv, attitude.csv): the four _ie (C_IE) or
// the four _je (C_JE), not both, not neither, not a part of one set. Sets *columns and
// *frame; the error names the header line.
bool ReadAttitudeColumns(const CsvTable& csv, std::array<std::string, 4>* columns,
                         AttitudeFrame* frame, std::string* error);

// Physical ranges shared by images.csv and the telemetry streams: outside them a value
// is a unit or column mistake, not a measurement (docs/format.md gives the reasons).
constexpr double kMinOrbitRadiusM = 6.35e6;       // just inside the polar radius
constexpr double kMaxOrbitRadiusM = 5.0e7;        // beyond geostationary (42,164 km)
constexpr double kMaxSigmaPosM = 1.0e4;           // 10 km: no GPS or orbit fit
constexpr double kMaxSigmaAttitudeArcsec = 3600;  // 1 deg: no star tracker
// A sigma below a millionth of its unit (px, arcsec, m) is no measurement's either: its
// weight would overflow the whitened residuals (1e-300 px gives NaN sds, not an error).
constexpr double kMinSigma = 1e-6;

// A camera clock (camera.csv, calibration.csv): an offset of 10 s or more is a wrong
// column or unit (ms for s), not a clock error: the attitude would be taken 10 s (tens of
// km of track) from the exposure. An sd above 1 s would let the offset wander as far.
constexpr double kMaxTimeOffsetS = 10.0;
constexpr double kMaxSigmaTimeOffsetS = 1.0;

// A sigma column in [kMinSigma, max]; `unit_why` names the unit and why the ceiling
// ("arcsec: a sigma above 1 deg is no star tracker's").
bool ReadSigma(const CsvRow& row, const std::string& column, double max,
               const std::string& unit_why, double* sigma, std::string* error);

// A spacecraft position (ITRS, m) at a radius within [kMinOrbitRadiusM,
// kMaxOrbitRadiusM]: from the Earth's surface to beyond geostationary orbit.
bool CheckSpacecraftRadius(const CsvRow& row, const Eigen::Vector3d& position_m,
                           std::string* error);

// A point's ellipsoidal height within kMaxAbsHeightM of the ellipsoid: Everest is 8.8 km
// above it and the Dead Sea shore 0.4 km below; 20 km keeps any ground point (and the
// simulator's markers with their relief) and refuses heights in mm or cm.
constexpr double kMaxAbsHeightM = 2.0e4;
bool ReadHeightM(const CsvRow& row, const std::string& column, double* h_m,
                 std::string* error);

// Latitude in [-90, 90] deg, longitude in [-180, 180] deg.
bool ReadLatitudeDeg(const CsvRow& row, const std::string& column, double* lat_deg,
                     std::string* error);
bool ReadLongitudeDeg(const CsvRow& row, const std::string& column, double* lon_deg,
                      std::string* error);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_FIELD_READERS_H_
