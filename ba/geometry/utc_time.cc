// ISO 8601 UTC parsing is strict (fixed field widths, `Z` required) because image sets
// are machine-written; ERFA validates the calendar and leap seconds.
#include "ba/geometry/utc_time.h"

#include <erfa.h>
#include <erfam.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace boresight {
namespace {

bool Digits(const std::string& s, size_t pos, size_t n, int* value) {
  if (pos + n > s.size()) return false;
  int v = 0;
  for (size_t i = pos; i < pos + n; ++i) {
    if (!std::isdigit(static_cast<unsigned char>(s[i]))) return false;
    v = v * 10 + (s[i] - '0');
  }
  *value = v;
  return true;
}

}  // namespace

bool ParseIsoUtc(const std::string& text, UtcTime* time, std::string* error) {
  const std::string expected = "expected ISO 8601 UTC time YYYY-MM-DDTHH:MM:SS[.f]Z, found '" +
                               text + "'";
  int year, month, day, hour, minute, whole_sec;
  if (text.size() < 20 || !Digits(text, 0, 4, &year) || text[4] != '-' ||
      !Digits(text, 5, 2, &month) || text[7] != '-' || !Digits(text, 8, 2, &day) ||
      text[10] != 'T' || !Digits(text, 11, 2, &hour) || text[13] != ':' ||
      !Digits(text, 14, 2, &minute) || text[16] != ':' || !Digits(text, 17, 2, &whole_sec) ||
      text.back() != 'Z') {
    *error = expected;
    return false;
  }
  double sec = whole_sec;
  size_t pos = 19;
  if (text[pos] == '.') {
    const size_t first = ++pos;
    while (pos < text.size() && std::isdigit(static_cast<unsigned char>(text[pos]))) ++pos;
    if (pos == first) {
      *error = expected;
      return false;
    }
    // strtod of "0.<digits>" is correctly rounded, unlike summing digit by digit.
    sec += std::strtod(("0." + text.substr(first, pos - first)).c_str(), nullptr);
  }
  if (pos != text.size() - 1) {
    *error = expected;
    return false;
  }
  if (hour > 23 || minute > 59) {
    *error = "expected hour 0-23 and minute 0-59, found '" + text + "'";
    return false;
  }
  const int status = eraDtf2d("UTC", year, month, day, hour, minute, sec, &time->jd1,
                              &time->jd2);
  // ERFA: +1 dubious year (beyond its leap-second table) is accepted; +2 (a second past
  // the end of a day without a leap second) and negative codes are invalid.
  if (status < 0 || status >= 2) {
    *error = "expected a valid UTC calendar date and time (leap seconds only where one "
             "occurred), found '" + text + "'";
    return false;
  }
  return true;
}

std::string FormatIsoUtc(const UtcTime& time, int decimals) {
  int ihmsf[4];
  int iy, im, id;
  eraD2dtf("UTC", decimals, time.jd1, time.jd2, &iy, &im, &id, ihmsf);
  char buf[64];
  if (decimals > 0) {
    std::snprintf(buf, sizeof(buf), "%04d-%02d-%02dT%02d:%02d:%02d.%0*dZ", iy, im, id,
                  ihmsf[0], ihmsf[1], ihmsf[2], decimals, ihmsf[3]);
  } else {
    std::snprintf(buf, sizeof(buf), "%04d-%02d-%02dT%02d:%02d:%02dZ", iy, im, id,
                  ihmsf[0], ihmsf[1], ihmsf[2]);
  }
  return buf;
}

UtcTime AddSeconds(const UtcTime& time, double seconds) {
  double tai1, tai2;
  eraUtctai(time.jd1, time.jd2, &tai1, &tai2);
  tai2 += seconds / ERFA_DAYSEC;
  UtcTime out;
  eraTaiutc(tai1, tai2, &out.jd1, &out.jd2);
  return out;
}

double SecondsBetween(const UtcTime& a, const UtcTime& b) {
  double a1, a2, b1, b2;
  eraUtctai(a.jd1, a.jd2, &a1, &a2);
  eraUtctai(b.jd1, b.jd2, &b1, &b2);
  return ((b1 - a1) + (b2 - a2)) * ERFA_DAYSEC;
}

void UtcToTt(const UtcTime& utc, double* tt1, double* tt2) {
  double tai1, tai2;
  eraUtctai(utc.jd1, utc.jd2, &tai1, &tai2);
  eraTaitt(tai1, tai2, tt1, tt2);
}

void UtcToUt1(const UtcTime& utc, double ut1_utc_s, double* ut11, double* ut12) {
  eraUtcut1(utc.jd1, utc.jd2, ut1_utc_s, ut11, ut12);
}

double ModifiedJulianDate(const UtcTime& time) {
  return (time.jd1 - ERFA_DJM0) + time.jd2;
}

double TaiMinusUtcS(double mjd) {
  int year, month, day;
  double fraction, dat = 0.0;
  eraJd2cal(2400000.5, mjd, &year, &month, &day, &fraction);
  eraDat(year, month, day, fraction, &dat);
  return dat;
}

}  // namespace boresight
