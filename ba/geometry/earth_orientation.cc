// ERFA chain UTC -> (TT, UT1) -> eraC2t06a. Polar motion in the table is arcsec.
#include "ba/geometry/earth_orientation.h"

#include <erfa.h>
#include <erfam.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace boresight {
namespace {
constexpr double kArcsecToRad = ERFA_DAS2R;
// dERA/dUT1 (rad per UT1 second): 2 pi * 1.00273781191135448 / 86400 (IERS 2010).
constexpr double kEarthRotationRate = ERFA_D2PI * 1.00273781191135448 / ERFA_DAYSEC;
}  // namespace

EopTable::EopTable(std::vector<EopRow> rows) : rows_(std::move(rows)) {}

bool EopTable::At(const UtcTime& time, EarthOrientation* eop, std::string* error) const {
  if (rows_.empty()) {
    *eop = EarthOrientation{};
    return true;
  }
  const double mjd = ModifiedJulianDate(time);
  if (mjd < rows_.front().mjd || mjd > rows_.back().mjd) {
    *error = "expected a time within the eop table (" + rows_.front().date + " to " +
             rows_.back().date + "), found " + FormatIsoUtc(time, 3);
    return false;
  }
  auto upper = std::upper_bound(rows_.begin(), rows_.end(), mjd,
                                [](double m, const EopRow& r) { return m < r.mjd; });
  if (upper == rows_.end()) upper = rows_.end() - 1;
  const EopRow& b = *upper;
  const EopRow& a = upper == rows_.begin() ? *upper : *(upper - 1);
  const double span = b.mjd - a.mjd;
  const double f = span > 0.0 ? (mjd - a.mjd) / span : 0.0;
  eop->ut1_utc_s = a.ut1_utc_s + f * (b.ut1_utc_s - a.ut1_utc_s);
  // Across a leap second UT1-UTC steps by 1 s while UT1 itself runs on: interpolate the
  // continuous UT1-TAI there, or the whole day before the step would be up to 0.5 s
  // (7") off. Only such intervals take this path, so other tables' values are unchanged.
  const double dat_a = TaiMinusUtcS(a.mjd), dat_b = TaiMinusUtcS(b.mjd);
  if (dat_a != dat_b) {
    const double ut1_tai_a = a.ut1_utc_s - dat_a, ut1_tai_b = b.ut1_utc_s - dat_b;
    eop->ut1_utc_s = ut1_tai_a + f * (ut1_tai_b - ut1_tai_a) + TaiMinusUtcS(mjd);
  }
  eop->xp_rad = (a.xp_arcsec + f * (b.xp_arcsec - a.xp_arcsec)) * kArcsecToRad;
  eop->yp_rad = (a.yp_arcsec + f * (b.yp_arcsec - a.yp_arcsec)) * kArcsecToRad;
  return true;
}

Eigen::Matrix3d CelestialToTerrestrial(const UtcTime& time, const EarthOrientation& eop) {
  double tt1, tt2, ut11, ut12;
  UtcToTt(time, &tt1, &tt2);
  UtcToUt1(time, eop.ut1_utc_s, &ut11, &ut12);
  double rc2t[3][3];
  eraC2t06a(tt1, tt2, ut11, ut12, eop.xp_rad, eop.yp_rad, rc2t);
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = rc2t[i][j];
  return m;
}

Eigen::Vector3d EarthRotationRateItrs(const EarthOrientation& eop) {
  // The CIP in ITRS is W^T z, W = polar-motion matrix; to first order (xp, -yp, 1).
  const Eigen::Vector3d pole(eop.xp_rad, -eop.yp_rad, 1.0);
  return kEarthRotationRate * pole.normalized();
}

}  // namespace boresight
