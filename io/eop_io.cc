// The date text is kept as written (EopRow::date) so a round trip is exact; a row built
// in memory without it is written from its MJD.
#include "io/eop_io.h"

#include <erfa.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <vector>

#include "io/csv_table.h"
#include "io/csv_writer.h"
#include "io/text_file.h"

namespace boresight::io {
namespace {

bool ParseDate(const std::string& text, double* mjd) {
  if (text.size() != 10 || text[4] != '-' || text[7] != '-') return false;
  for (int i : {0, 1, 2, 3, 5, 6, 8, 9})
    if (!std::isdigit(static_cast<unsigned char>(text[i]))) return false;
  const int year = std::stoi(text.substr(0, 4));
  const int month = std::stoi(text.substr(5, 2));
  const int day = std::stoi(text.substr(8, 2));
  double djm0 = 0.0, djm = 0.0;
  if (eraCal2jd(year, month, day, &djm0, &djm) != 0) return false;
  *mjd = djm;  // ERFA's djm0 is 2400000.5, so djm is the MJD
  return true;
}

std::string DateOfMjd(double mjd) {
  int year, month, day;
  double fraction;
  eraJd2cal(2400000.5, mjd, &year, &month, &day, &fraction);
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%04d-%02d-%02d", year, month, day);
  return buf;
}

bool InRange(const CsvRow& row, const std::string& column, double value, double limit,
             const std::string& why, std::string* error) {
  if (std::abs(value) < limit) return true;
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%g", limit);
  *error = row.ColumnError(column, std::string("a value within +-") + buf + " " + why,
                           std::string(row.Text(column)));
  return false;
}

}  // namespace

bool ReadEopCsv(const std::string& path, EopTable* table, std::string* error) {
  const CsvSchema schema{"eop.csv", {"date", "ut1_utc_s", "xp_arcsec", "yp_arcsec"}, {}};
  CsvTable csv;
  if (!csv.Read(path, schema, error)) return false;
  std::vector<EopRow> rows;
  for (const CsvRow& row : csv.rows()) {
    EopRow r;
    r.date = std::string(row.Text("date"));
    if (!ParseDate(r.date, &r.mjd)) {
      *error = row.ColumnError("date", "a calendar date YYYY-MM-DD",
                               r.date.empty() ? "an empty field" : Quote(r.date));
      return false;
    }
    if (!rows.empty() && !(r.mjd > rows.back().mjd)) {
      *error = row.ColumnError("date", "a date after " + rows.back().date +
                                           " (one row per date, in order)",
                               Quote(r.date));
      return false;
    }
    if (!row.Number("ut1_utc_s", NumberRule::kAny, &r.ut1_utc_s, error) ||
        !row.Number("xp_arcsec", NumberRule::kAny, &r.xp_arcsec, error) ||
        !row.Number("yp_arcsec", NumberRule::kAny, &r.yp_arcsec, error) ||
        !InRange(row, "ut1_utc_s", r.ut1_utc_s, kMaxUt1UtcS, "s (leap seconds keep it so)",
                 error) ||
        !InRange(row, "xp_arcsec", r.xp_arcsec, kMaxPolarMotionArcsec,
                 "arcsec (observed polar motion stays within 0.6 arcsec)", error) ||
        !InRange(row, "yp_arcsec", r.yp_arcsec, kMaxPolarMotionArcsec,
                 "arcsec (observed polar motion stays within 0.6 arcsec)", error))
      return false;
    rows.push_back(r);
  }
  if (rows.empty()) {
    *error = path + ": expected at least one row of Earth orientation parameters, found "
             "only the header (remove eop.csv to use zero UT1-UTC and polar motion)";
    return false;
  }
  *table = EopTable(std::move(rows));
  return true;
}

bool EopCsvText(const EopTable& table, const std::vector<EopExtraColumn>& extra,
                const std::string& file_label, std::string* text, std::string* error) {
  std::vector<std::string> columns = {"date", "ut1_utc_s", "xp_arcsec", "yp_arcsec"};
  for (const EopExtraColumn& c : extra) columns.push_back(c.first);
  CsvWriter out(file_label, columns);
  for (size_t i = 0; i < table.rows().size(); ++i) {
    const EopRow& r = table.rows()[i];
    out.Text(r.date.empty() ? DateOfMjd(r.mjd) : r.date);
    out.Number(r.ut1_utc_s);
    out.Number(r.xp_arcsec);
    out.Number(r.yp_arcsec);
    for (const EopExtraColumn& c : extra) out.Text(c.second.at(i));
    out.EndRow();
  }
  if (!out.ok()) {
    *error = out.error();
    return false;
  }
  *text = out.content();
  return true;
}

bool WriteEopCsv(const EopTable& table, const std::string& path, std::string* error) {
  std::string text;
  return EopCsvText(table, {}, path, &text, error) && WriteTextFile(path, text, error);
}

}  // namespace boresight::io
