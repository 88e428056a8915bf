// UTC instants as ERFA two-part Julian dates, parsed from and printed as ISO 8601 with a
// trailing `Z`. Leap seconds are ERFA's: a UTC day that has one has 86401 s, and
// 23:59:60.x is a valid time on it. Arithmetic goes through TAI so it is uniform.
#ifndef BORESIGHT_BA_GEOMETRY_UTC_TIME_H_
#define BORESIGHT_BA_GEOMETRY_UTC_TIME_H_

#include <string>

namespace boresight {

// A UTC instant in ERFA's quasi-JD form (jd1 + jd2, see eraDtf2d).
struct UtcTime {
  double jd1 = 0.0;
  double jd2 = 0.0;
};

// Parses `YYYY-MM-DDTHH:MM:SS[.fraction]Z`. On failure returns false and sets *error to
// "expected ..., found ..." (no file or line: the caller adds them).
bool ParseIsoUtc(const std::string& text, UtcTime* time, std::string* error);

// Prints `YYYY-MM-DDTHH:MM:SS.ffffffZ` with `decimals` digits of seconds (0..9).
std::string FormatIsoUtc(const UtcTime& time, int decimals = 6);

// time + seconds, counted in SI seconds (through TAI, so leap seconds count).
UtcTime AddSeconds(const UtcTime& time, double seconds);

// (b - a) in SI seconds.
double SecondsBetween(const UtcTime& a, const UtcTime& b);

// Terrestrial Time and UT1 for the same instant (two-part JDs), ut1_utc in seconds.
void UtcToTt(const UtcTime& utc, double* tt1, double* tt2);
void UtcToUt1(const UtcTime& utc, double ut1_utc_s, double* ut11, double* ut12);

// Modified Julian Date (UTC) of the instant, for table look-ups (days).
double ModifiedJulianDate(const UtcTime& time);

// TAI - UTC (s) at the UTC Modified Julian Date `mjd`, from ERFA's leap-second table
// (eraDat): 37 s since 2017-01-01. GPS time runs 19 s behind TAI.
double TaiMinusUtcS(double mjd);

}  // namespace boresight

#endif  // BORESIGHT_BA_GEOMETRY_UTC_TIME_H_
