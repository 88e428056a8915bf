// `boresight eop`: eop.csv (docs/format.md: date, ut1_utc_s, xp_arcsec, yp_arcsec) from
// the IERS Rapid Service's finals2000A file, its Bulletin A values day by day, with each
// day's I/P flags kept in extra_ columns (the reader ignores them) so that a set can be
// seen to rest on predictions; or from the EOP 14 C04 series (final values, no flags).
// The one output file appears whole or not at all.
#include <gflags/gflags.h>

#include <iostream>
#include <string>
#include <vector>

#include "apps/command.h"
#include "apps/common_flags.h"
#include "io/eop_io.h"
#include "io/iers_eop_io.h"
#include "io/output_dir.h"

DEFINE_string(from_iers, "",
              "IERS finals2000A file to convert (finals2000A.all, .data or .daily, as "
              "the IERS Rapid Service publishes it), or with --iers_format=c04 an EOP 14 "
              "C04 file; writes --out");
DEFINE_string(iers_format, "finals2000a",
              "format of --from_iers: finals2000a (Bulletin A, I/P flags) or c04 (EOP 14 "
              "C04, final values)");

namespace boresight::app {
namespace {

constexpr char kName[] = "eop";

// "IERS values to D1, predictions from D2" for one flag of the series.
std::string FlagSpan(const io::IersEopSeries& series, char io::IersEopDay::*flag) {
  const auto& days = series.days;
  size_t first_p = days.size();
  for (size_t i = 0; i < days.size(); ++i)
    if (days[i].*flag == 'P') {
      first_p = i;
      break;
    }
  std::string text;
  if (first_p > 0) text = "IERS values to " + days[first_p - 1].eop.date;
  if (first_p < days.size())
    text += (text.empty() ? "" : ", ") + std::string("predictions from ") +
            days[first_p].eop.date;
  return text;
}

// A day flagged I after one flagged P would mean the file is not one release.
bool CheckFlagOrder(const std::string& path, const io::IersEopSeries& series,
                    char io::IersEopDay::*flag, const char* what, std::string* error) {
  const io::IersEopDay* predicted = nullptr;
  for (const io::IersEopDay& d : series.days) {
    if (d.*flag == 'P' && predicted == nullptr) predicted = &d;
    if (d.*flag == 'I' && predicted != nullptr) {
      *error = path + ":" + std::to_string(d.line) + ": expected " + what +
               " predictions (P) from line " + std::to_string(predicted->line) +
               " on, found an IERS value (I) after them";
      return false;
    }
  }
  return true;
}

int RunEop() {
  if (FLAGS_from_iers.empty()) return UsageError(kName, "missing --from_iers=FILE");
  if (FLAGS_out.empty()) return UsageError(kName, "missing --out=eop.csv");
  const bool c04 = FLAGS_iers_format == "c04";
  if (!c04 && FLAGS_iers_format != "finals2000a")
    return UsageError(kName, "--iers_format: expected finals2000a or c04, found '" +
                                 FLAGS_iers_format + "'");
  io::IersEopSeries series;
  std::string error;
  const bool read =
      c04 ? io::ReadIersC04(FLAGS_from_iers, &series, &error)
          : io::ReadIersFinals2000A(FLAGS_from_iers, &series, &error) &&
                CheckFlagOrder(FLAGS_from_iers, series,
                               &io::IersEopDay::polar_motion_flag, "polar-motion",
                               &error) &&
                CheckFlagOrder(FLAGS_from_iers, series, &io::IersEopDay::ut1_utc_flag,
                               "UT1-UTC", &error);
  if (!read) {
    std::cerr << error << "\n";
    return kExitBadData;
  }
  std::vector<EopRow> rows;
  io::EopExtraColumn pm_flags{"extra_polar_motion_flag", {}};
  io::EopExtraColumn ut1_flags{"extra_ut1_utc_flag", {}};
  for (const io::IersEopDay& d : series.days) {
    rows.push_back(d.eop);
    pm_flags.second.push_back(std::string(1, d.polar_motion_flag));
    ut1_flags.second.push_back(std::string(1, d.ut1_utc_flag));
  }
  const EopTable table(std::move(rows));
  std::string text;
  // C04 has no flags: its eop.csv has the four columns alone.
  const std::vector<io::EopExtraColumn> extra =
      c04 ? std::vector<io::EopExtraColumn>{}
          : std::vector<io::EopExtraColumn>{pm_flags, ut1_flags};
  if (!io::EopCsvText(table, extra, FLAGS_out, &text, &error) ||
      !io::WriteNewFile(FLAGS_out, text, &error)) {
    std::cerr << "boresight " << kName << ": " << error << "\n";
    return kExitBadData;
  }
  const auto& days = series.days;
  std::cout << FLAGS_out << ": " << days.size() << " days, " << days.front().eop.date
            << " to " << days.back().eop.date << ", from " << FLAGS_from_iers;
  if (c04) {
    std::cout << " (EOP 14 C04, final values";
    if (series.header_lines > 0)
      std::cout << "; " << series.header_lines << " header line(s) skipped";
    std::cout << ")\n";
    return kExitOk;
  }
  std::cout << " (finals2000A, Bulletin A)\n  polar motion: "
            << FlagSpan(series, &io::IersEopDay::polar_motion_flag)
            << "\n  UT1-UTC: " << FlagSpan(series, &io::IersEopDay::ut1_utc_flag) << "\n";
  if (series.trailing_days_without_values > 0)
    std::cout << "  " << series.trailing_days_without_values
              << " day(s) after the last values have none (past the predictions): "
                 "not written\n";
  return kExitOk;
}

const Registrar kRegistrar({
    .name = kName,
    .summary = "convert the IERS finals2000A (or EOP 14 C04) file to eop.csv "
               "(docs/flight-data.md)",
    .usage = "boresight eop --from_iers=finals2000A.all --out=eop.csv "
             "[--iers_format=finals2000a|c04]",
    .flag_files = {"apps/cmd_eop.cc"},
    .common_flags = {"out"},
    .out_is_file = true,
    .run = RunEop,
});

}  // namespace
}  // namespace boresight::app
