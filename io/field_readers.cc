// Typed readers of image-set fields (quaternions, times, roles, sigmas) on top of the
// strict CSV layer; each error names the column and what was found.
#include "io/field_readers.h"

#include <cmath>
#include <limits>

#include "io/number_format.h"

namespace boresight::io {

bool ReadUnitQuaternion(const CsvRow& row, const std::array<std::string, 4>& columns,
                        Eigen::Quaterniond* q, std::string* error) {
  double c[4];
  for (int i = 0; i < 4; ++i)
    if (!row.Number(columns[i], NumberRule::kAny, &c[i], error)) return false;
  const double norm = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2] + c[3] * c[3]);
  if (!(std::abs(norm - 1.0) <= kQuaternionNormTolerance)) {
    *error = row.RowError("a unit quaternion " + columns[0] + ", " + columns[1] + ", " +
                              columns[2] + ", " + columns[3] + " (|norm - 1| <= 1e-6)",
                          "norm " + FormatNumber(norm));
    return false;
  }
  // Dividing by a norm that is 1 to rounding would change the last bit of a value that
  // was written from a unit quaternion: leave those alone.
  const double scale =
      std::abs(norm - 1.0) <= 4 * std::numeric_limits<double>::epsilon() ? 1.0 : norm;
  *q = Eigen::Quaterniond(c[0] / scale, c[1] / scale, c[2] / scale, c[3] / scale);
  return true;
}

bool ReadAttitudeColumns(const CsvTable& csv, std::array<std::string, 4>* columns,
                         AttitudeFrame* frame, std::string* error) {
  const std::array<std::string, 4> ie = {"qw_ie", "qx_ie", "qy_ie", "qz_ie"};
  const std::array<std::string, 4> je = {"qw_je", "qx_je", "qy_je", "qz_je"};
  bool any_ie = false, any_je = false;
  for (int i = 0; i < 4; ++i) {
    any_ie = any_ie || csv.Has(ie[i]);
    any_je = any_je || csv.Has(je[i]);
  }
  if (any_ie == any_je) {
    *error = csv.HeaderError(
        "either the inertial attitude columns qw_ie, qx_ie, qy_ie, qz_ie or the "
        "Earth-fixed qw_je, qx_je, qy_je, qz_je",
        any_ie ? "columns of both" : "neither");
    return false;
  }
  *columns = any_ie ? ie : je;
  for (const std::string& c : *columns) {
    if (!csv.Has(c)) {
      *error = csv.HeaderError(
          "column " + c + " (with the other " + (any_ie ? "_ie" : "_je") + " columns)",
          "no such column");
      return false;
    }
  }
  *frame = any_ie ? AttitudeFrame::kInertial : AttitudeFrame::kEarthFixed;
  return true;
}

bool ReadHeightM(const CsvRow& row, const std::string& column, double* h_m,
                 std::string* error) {
  if (!row.Number(column, NumberRule::kAny, h_m, error)) return false;
  if (!(std::fabs(*h_m) <= kMaxAbsHeightM)) {
    *error = row.ColumnError(column,
                             "an ellipsoidal height within 20000 m of the ellipsoid (m, "
                             "not mm or cm)",
                             Quote(row.Text(column)));
    return false;
  }
  return true;
}

bool ReadLatitudeDeg(const CsvRow& row, const std::string& column, double* lat_deg,
                     std::string* error) {
  if (!row.Number(column, NumberRule::kAny, lat_deg, error)) return false;
  if (*lat_deg < -90.0 || *lat_deg > 90.0) {
    *error = row.ColumnError(column, "a latitude in [-90, 90] deg", Quote(row.Text(column)));
    return false;
  }
  return true;
}

bool ReadLongitudeDeg(const CsvRow& row, const std::string& column, double* lon_deg,
                      std::string* error) {
  if (!row.Number(column, NumberRule::kAny, lon_deg, error)) return false;
  if (*lon_deg < -180.0 || *lon_deg > 180.0) {
    *error =
        row.ColumnError(column, "a longitude in [-180, 180] deg", Quote(row.Text(column)));
    return false;
  }
  return true;
}

bool ReadSigma(const CsvRow& row, const std::string& column, double max,
               const std::string& unit_why, double* sigma, std::string* error) {
  if (!row.Number(column, NumberRule::kPositive, sigma, error)) return false;
  if (*sigma >= kMinSigma && *sigma <= max) return true;
  *error = row.ColumnError(column,
                           "a sigma within [" + FormatNumber(kMinSigma) + ", " +
                               FormatNumber(max) + "] (" + unit_why + ")",
                           Quote(row.Text(column)));
  return false;
}

bool CheckSpacecraftRadius(const CsvRow& row, const Eigen::Vector3d& position_m,
                           std::string* error) {
  const double radius = position_m.norm();
  if (radius >= kMinOrbitRadiusM && radius <= kMaxOrbitRadiusM) return true;
  *error = row.RowError(
      "a position x_m, y_m, z_m at a radius within [6350, 50000] km (from the Earth's "
      "surface to beyond geostationary orbit)",
      "radius " + FormatWith("%.3f", radius / 1000.0) + " km");
  return false;
}

}  // namespace boresight::io
