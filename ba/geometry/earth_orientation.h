// Earth orientation: C_JI(t), the IAU 2006/2000A celestial-to-terrestrial matrix
// (GCRS -> ITRS, v_J = C_JI v_I) from ERFA, and the table of Earth orientation
// parameters (UT1-UTC, polar motion) it takes, interpolated linearly in time.
// Without a table, UT1-UTC and polar motion are zero (a 0.9 s UT1 error is 13").
#ifndef BORESIGHT_BA_GEOMETRY_EARTH_ORIENTATION_H_
#define BORESIGHT_BA_GEOMETRY_EARTH_ORIENTATION_H_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "ba/geometry/utc_time.h"

namespace boresight {

// Earth orientation parameters at one instant. Units: s, rad.
struct EarthOrientation {
  double ut1_utc_s = 0.0;
  double xp_rad = 0.0;
  double yp_rad = 0.0;
};

// One row of eop.csv: a UTC date (midnight) and its parameters.
struct EopRow {
  double mjd = 0.0;  // Modified Julian Date of 00:00 UTC of the row's date
  std::string date;  // YYYY-MM-DD as written in the file (kept for exact round trips)
  double ut1_utc_s = 0.0;
  double xp_arcsec = 0.0;
  double yp_arcsec = 0.0;
};

// A table of daily EOP rows sorted by date. Empty = "no table": zero parameters.
class EopTable {
 public:
  EopTable() = default;
  explicit EopTable(std::vector<EopRow> rows);  // rows must be sorted, unique dates

  bool empty() const { return rows_.empty(); }
  const std::vector<EopRow>& rows() const { return rows_; }

  // Parameters at `time`, linear between the two surrounding rows. Returns false with
  // *error set if the table is non-empty and `time` is outside it (no extrapolation:
  // UT1-UTC jumps at leap seconds and drifts 2 ms a day).
  bool At(const UtcTime& time, EarthOrientation* eop, std::string* error) const;

 private:
  std::vector<EopRow> rows_;
};

// C_JI(t): GCRS -> ITRS, IAU 2006/2000A, CIO based (eraC2t06a).
Eigen::Matrix3d CelestialToTerrestrial(const UtcTime& time, const EarthOrientation& eop);

// The Earth's angular velocity vector in ITRS (rad/s): the rate of the Earth rotation
// angle about the Celestial Intermediate Pole (which polar motion tilts off the z axis).
Eigen::Vector3d EarthRotationRateItrs(const EarthOrientation& eop);

}  // namespace boresight

#endif  // BORESIGHT_BA_GEOMETRY_EARTH_ORIENTATION_H_
