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

// Latitude in [-90, 90] deg, longitude in [-180, 180] deg.
bool ReadLatitudeDeg(const CsvRow& row, const std::string& column, double* lat_deg,
                     std::string* error);
bool ReadLongitudeDeg(const CsvRow& row, const std::string& column, double* lon_deg,
                      std::string* error);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_FIELD_READERS_H_
