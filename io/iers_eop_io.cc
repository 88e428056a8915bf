// A field is read by its columns alone (Fortran fixed width: no separators to trust),
// its blanks trimmed, and must be wholly a number; the calendar date of columns 1-6 is
// checked against the MJD through ERFA so a shifted column cannot pass as data.
#include "io/iers_eop_io.h"

#include <erfa.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string_view>

#include "io/csv_table.h"
#include "io/eop_io.h"
#include "io/number_format.h"

namespace boresight::io {
namespace {

// A field of finals2000A: columns first..last, 1-based and inclusive as the readme.
struct Field {
  int first, last;
  const char* what;
};
constexpr Field kYear{1, 2, "year"};
constexpr Field kMonth{3, 4, "month"};
constexpr Field kDay{5, 6, "day"};
constexpr Field kMjd{8, 15, "MJD"};
constexpr Field kPolarMotionFlag{17, 17, "polar-motion flag"};
constexpr Field kXp{19, 27, "Bulletin A PM-x, arcsec"};
constexpr Field kYp{38, 46, "Bulletin A PM-y, arcsec"};
constexpr Field kUt1Flag{58, 58, "UT1-UTC flag"};
constexpr Field kUt1Utc{59, 68, "Bulletin A UT1-UTC, s"};
constexpr int kMinLength = kUt1Utc.last;

// EOP 14 C04, FORMAT(3(I4),I7,2(F11.6),2(F12.7),...): the date, the MJD (0h UTC), x and
// y (arcsec), UT1-UTC (s); LOD, dX, dY and the errors after them are not read.
constexpr Field kC04Year{1, 4, "year"};
constexpr Field kC04Month{5, 8, "month"};
constexpr Field kC04Day{9, 12, "day"};
constexpr Field kC04Mjd{13, 19, "MJD"};
constexpr Field kC04Xp{20, 30, "x pole, arcsec"};
constexpr Field kC04Yp{31, 41, "y pole, arcsec"};
constexpr Field kC04Ut1Utc{42, 53, "UT1-UTC, s"};

class LineReader {
 public:
  LineReader(const std::string& path, int line, std::string_view text)
      : path_(path), line_(line), text_(text) {}

  std::string_view Raw(const Field& f) const {
    if (static_cast<int>(text_.size()) < f.first) return {};
    return text_.substr(f.first - 1, f.last - f.first + 1);
  }
  std::string_view Trimmed(const Field& f) const {
    std::string_view s = Raw(f);
    while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
    while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
    return s;
  }

  std::string Error(const Field& f, const std::string& expected,
                    const std::string& found) const {
    std::string where = f.first == f.last ? "column " + std::to_string(f.first)
                                          : "columns " + std::to_string(f.first) + "-" +
                                                std::to_string(f.last);
    return path_ + ":" + std::to_string(line_) + ": " + where + " (" + f.what +
           "): expected " + expected + ", found " + found;
  }
  std::string LineError(const std::string& expected, const std::string& found) const {
    return path_ + ":" + std::to_string(line_) + ": expected " + expected + ", found " +
           found;
  }

  bool Number(const Field& f, double* value, std::string* error) const {
    const std::string_view s = Trimmed(f);
    if (s.empty()) {
      *error = Error(f, "a number", "blanks");
      return false;
    }
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), *value);
    if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(*value)) {
      *error = Error(f, "a number", Quote(Raw(f)));
      return false;
    }
    return true;
  }

  bool Integer(const Field& f, int* value, std::string* error) const {
    const std::string_view s = Trimmed(f);
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), *value);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size()) {
      *error = Error(f, "a whole number", s.empty() ? "blanks" : Quote(Raw(f)));
      return false;
    }
    return true;
  }

  bool Flag(const Field& f, char* flag, std::string* error) const {
    const std::string_view s = Raw(f);
    if (s == "I" || s == "P") {
      *flag = s[0];
      return true;
    }
    *error =
        Error(f, "I (IERS value) or P (prediction)", s == " " ? "a blank" : Quote(s));
    return false;
  }

  // Columns 16 onwards blank: a date with no values (finals2000A.all past its horizon).
  bool HasNoValues() const {
    return text_.size() <= 15 || text_.find_first_not_of(' ', 15) == std::string::npos;
  }

  size_t size() const { return text_.size(); }

 private:
  const std::string& path_;
  int line_;
  std::string_view text_;
};

std::string Whole(double value) { return FormatWith("%.0f", value); }

bool InRange(const LineReader& in, const Field& f, double value, double limit,
             const std::string& why, std::string* error) {
  if (std::abs(value) < limit) return true;
  *error = in.Error(f, "a value within +-" + FormatNumber(limit) + " " + why,
                    FormatNumber(value));
  return false;
}

bool InRanges(const LineReader& in, const Field& xp, const Field& yp, const Field& ut1,
              const EopRow& row, std::string* error) {
  const std::string pole_why = "arcsec (observed polar motion stays within 0.6 arcsec)";
  return InRange(in, xp, row.xp_arcsec, kMaxPolarMotionArcsec, pole_why, error) &&
         InRange(in, yp, row.yp_arcsec, kMaxPolarMotionArcsec, pole_why, error) &&
         InRange(in, ut1, row.ut1_utc_s, kMaxUt1UtcS, "s (leap seconds keep it so)",
                 error);
}

// Columns 1-15: the date and its MJD, which must agree.
bool ReadDate(const LineReader& in, EopRow* row, std::string* error) {
  if (static_cast<int>(in.size()) < kMjd.last) {
    *error = in.LineError("a finals2000A line of at least " + std::to_string(kMjd.last) +
                              " characters (YYMMDD MJD)",
                          std::to_string(in.size()) + " characters");
    return false;
  }
  int yy = 0, month = 0, dd = 0;
  double mjd = 0.0;
  if (!in.Integer(kYear, &yy, error) || !in.Integer(kMonth, &month, error) ||
      !in.Integer(kDay, &dd, error) || !in.Number(kMjd, &mjd, error))
    return false;
  if (mjd != std::floor(mjd)) {
    *error = in.Error(kMjd, "a whole day (values at 0h UTC)", FormatNumber(mjd));
    return false;
  }
  int year = 0, m = 0, d = 0;
  double fraction = 0.0;
  if (eraJd2cal(2400000.5, mjd, &year, &m, &d, &fraction) != 0) {
    *error = in.Error(kMjd, "an MJD of a calendar date", Whole(mjd));
    return false;
  }
  if (yy != year % 100 || month != m || dd != d) {
    char date[16];
    std::snprintf(date, sizeof(date), "%02d%02d%02d", year % 100, m, d);
    *error = in.LineError(std::string("columns 1-6 to be the date of MJD ") + Whole(mjd) +
                              " (" + date + ")",
                          Quote(in.Raw({1, 6, ""})));
    return false;
  }
  char iso[16];
  std::snprintf(iso, sizeof(iso), "%04d-%02d-%02d", year, m, d);
  row->mjd = mjd;
  row->date = iso;
  return true;
}

// Columns 17-68: the flags and Bulletin A values.
bool ReadValues(const LineReader& in, IersEopDay* day, std::string* error) {
  if (static_cast<int>(in.size()) < kMinLength) {
    *error = in.LineError("a finals2000A line of at least " + std::to_string(kMinLength) +
                              " characters (UT1-UTC in columns 59-68)",
                          std::to_string(in.size()) + " characters");
    return false;
  }
  if (!in.Flag(kPolarMotionFlag, &day->polar_motion_flag, error) ||
      !in.Number(kXp, &day->eop.xp_arcsec, error) ||
      !in.Number(kYp, &day->eop.yp_arcsec, error) ||
      !in.Flag(kUt1Flag, &day->ut1_utc_flag, error) ||
      !in.Number(kUt1Utc, &day->eop.ut1_utc_s, error))
    return false;
  return InRanges(in, kXp, kYp, kUt1Utc, day->eop, error);
}

// Columns 1-53 of a C04 line: the date, its MJD and the values.
bool ReadC04Day(const LineReader& in, IersEopDay* day, std::string* error) {
  if (static_cast<int>(in.size()) < kC04Ut1Utc.last) {
    *error =
        in.LineError("an EOP C04 line of at least " + std::to_string(kC04Ut1Utc.last) +
                         " characters (UT1-UTC in columns 42-53)",
                     std::to_string(in.size()) + " characters");
    return false;
  }
  int year = 0, month = 0, dd = 0, mjd = 0;
  if (!in.Integer(kC04Year, &year, error) || !in.Integer(kC04Month, &month, error) ||
      !in.Integer(kC04Day, &dd, error) || !in.Integer(kC04Mjd, &mjd, error))
    return false;
  double djm0 = 0.0, djm = 0.0;
  if (eraCal2jd(year, month, dd, &djm0, &djm) != 0 || djm != mjd) {
    *error = in.LineError("columns 1-12 to be the date of MJD " + std::to_string(mjd),
                          Quote(in.Raw({1, 12, ""})));
    return false;
  }
  char iso[16];
  std::snprintf(iso, sizeof(iso), "%04d-%02d-%02d", year, month, dd);
  day->eop.mjd = mjd;
  day->eop.date = iso;
  if (!in.Number(kC04Xp, &day->eop.xp_arcsec, error) ||
      !in.Number(kC04Yp, &day->eop.yp_arcsec, error) ||
      !in.Number(kC04Ut1Utc, &day->eop.ut1_utc_s, error))
    return false;
  return InRanges(in, kC04Xp, kC04Yp, kC04Ut1Utc, day->eop, error);
}

// The whole file `path` into *content; `what` names the format in the error.
bool ReadWhole(const std::string& path, const std::string& what, std::string* content,
               std::string* error) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    *error = path + ": expected a readable " + what + " file, found nothing";
    return false;
  }
  std::stringstream buffer;
  buffer << file.rdbuf();
  *content = buffer.str();
  if (file.bad()) {
    *error = path + ": expected a readable " + what + " file, found a read error";
    return false;
  }
  return true;
}

// Calls `line(number, text)` for each line of `content` that is not blank (CR of CRLF
// dropped); stops at the first false.
template <typename F>
bool ForEachLine(const std::string& content, F line) {
  int number = 0;
  for (size_t begin = 0; begin < content.size();) {
    size_t end = content.find('\n', begin);
    if (end == std::string::npos) end = content.size();
    std::string_view text(content.data() + begin, end - begin);
    begin = end + 1;
    ++number;
    if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
    if (text.find_first_not_of(' ') == std::string_view::npos) continue;
    if (!line(number, text)) return false;
  }
  return true;
}

// Days must follow each other: one line per day, in order.
bool CheckAfter(const LineReader& in, const Field& mjd_field, const IersEopDay* previous,
                const IersEopDay& day, std::string* error) {
  if (previous == nullptr || day.eop.mjd > previous->eop.mjd) return true;
  *error = in.Error(mjd_field,
                    "an MJD after " + Whole(previous->eop.mjd) + " (line " +
                        std::to_string(previous->line) + "; one line per day, in order)",
                    Whole(day.eop.mjd));
  return false;
}

}  // namespace

bool ReadIersFinals2000A(const std::string& path, IersEopSeries* series,
                         std::string* error) {
  std::string content;
  if (!ReadWhole(path, "finals2000A", &content, error)) return false;
  IersEopSeries out;
  IersEopDay last;  // the last dated line, with values or not
  int first_blank_line = 0;
  const bool ok = ForEachLine(content, [&](int number, std::string_view text) {
    const LineReader in(path, number, text);
    IersEopDay day;
    day.line = number;
    if (!ReadDate(in, &day.eop, error) ||
        !CheckAfter(in, kMjd, last.line ? &last : nullptr, day, error))
      return false;
    last = day;
    if (in.HasNoValues()) {
      if (first_blank_line == 0) first_blank_line = number;
      ++out.trailing_days_without_values;
      return true;
    }
    if (first_blank_line != 0) {
      *error = path + ":" + std::to_string(first_blank_line) +
               ": expected polar motion and UT1-UTC (columns 17-68), found blanks "
               "before line " +
               std::to_string(number) +
               " with values (only the days after the predictions may have none)";
      return false;
    }
    if (!ReadValues(in, &day, error)) return false;
    out.days.push_back(day);
    return true;
  });
  if (!ok) return false;
  if (out.days.empty()) {
    *error = path + ": expected finals2000A lines with polar motion and UT1-UTC, found " +
             (content.empty() ? std::string("an empty file") : "none");
    return false;
  }
  *series = std::move(out);
  return true;
}

bool ReadIersC04(const std::string& path, IersEopSeries* series, std::string* error) {
  std::string content;
  if (!ReadWhole(path, "EOP C04", &content, error)) return false;
  IersEopSeries out;
  const bool ok = ForEachLine(content, [&](int number, std::string_view text) {
    const LineReader in(path, number, text);
    // The header is every line before the first that starts with a year.
    const std::string_view year = in.Raw(kC04Year);
    const bool dated = year.size() == 4 &&
                       year.find_first_not_of("0123456789") == std::string_view::npos;
    if (out.days.empty() && !dated) {
      ++out.header_lines;
      return true;
    }
    IersEopDay day;
    day.line = number;
    if (!ReadC04Day(in, &day, error) ||
        !CheckAfter(in, kC04Mjd, out.days.empty() ? nullptr : &out.days.back(), day,
                    error))
      return false;
    out.days.push_back(day);
    return true;
  });
  if (!ok) return false;
  if (out.days.empty()) {
    *error = path + ": expected EOP C04 lines (YYYY MM DD MJD x y UT1-UTC ...), found " +
             (content.empty() ? std::string("an empty file") : "none");
    return false;
  }
  *series = std::move(out);
  return true;
}

}  // namespace boresight::io
