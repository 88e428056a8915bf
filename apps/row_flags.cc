// Rows-file flags (see row_flags.h): one reading, with one set of messages, for the
// experiment's rows and plan's --row.
#include "apps/row_flags.h"

#include <gflags/gflags.h>

#include <filesystem>
#include <utility>

#include "apps/command.h"
#include "apps/flag_ranges.h"
#include "apps/scenario_flags.h"

namespace boresight::app {

namespace {

bool IsScenarioFlag(const std::string& name) {
  gflags::CommandLineFlagInfo info;
  const std::string suffix = "apps/scenario_flags.cc";
  return gflags::GetCommandLineFlagInfo(name.c_str(), &info) &&
         info.filename.size() >= suffix.size() &&
         info.filename.compare(info.filename.size() - suffix.size(), suffix.size(),
                               suffix) == 0;
}

}  // namespace

bool SplitRowFlags(const io::RowSpec& spec, const std::string& rows_path, RowFlags* out,
                   std::string* error) {
  *out = RowFlags{};
  out->where = rows_path + ":" + std::to_string(spec.line);
  const std::string kPrefix = "--calibration.";
  std::string flagfile;
  for (const std::string& flag : spec.flags) {
    if (flag.rfind(kPrefix, 0) != 0)
      out->scenario.push_back(flag);
    else if (flag.rfind(kPrefix + "flagfile=", 0) == 0)
      flagfile = flag.substr(kPrefix.size() + 9);
    else
      out->calibration.push_back("--" + flag.substr(kPrefix.size()));
  }
  if (!out->calibration.empty() && flagfile.empty()) {
    *error = out->where +
             ": expected --calibration.flagfile=FILE with the --calibration.* "
             "overrides, found none";
    return false;
  }
  if (!flagfile.empty()) {
    const std::filesystem::path file =
        std::filesystem::path(flagfile).is_absolute()
            ? std::filesystem::path(flagfile)
            : std::filesystem::path(rows_path).parent_path() / flagfile;
    out->calibration_flagfile = file.string();
  }
  return true;
}

bool SetScenarioFlags(const std::vector<std::string>& flags, const std::string& where,
                      std::string* error) {
  for (const std::string& flag : flags) {
    const size_t eq = flag.find('=');
    const std::string name = flag.substr(2, eq == std::string::npos ? eq : eq - 2);
    const std::string value = eq == std::string::npos ? "" : flag.substr(eq + 1);
    if (!IsScenarioFlag(name)) {
      *error = where +
               ": expected a scenario flag (boresight simulate --help), found '--" +
               name + "'";
      return false;
    }
    if (gflags::SetCommandLineOption(name.c_str(), value.c_str()).empty()) {
      *error =
          where + ": expected a valid value of --" + name + ", found '" + value + "'";
      return false;
    }
    if (const std::string why = CheckFlagValue(name, value); !why.empty()) {
      *error = where + ": " + why;  // the range a flag has on the command line
      return false;
    }
  }
  return true;
}

bool CalibrationScenarioOf(const std::string& command, const RowFlags& row,
                           ScenarioOptions* out, std::string* error) {
  gflags::FlagSaver saver;  // the calibration's flags apply to it only
  if (!ApplyFlagfile(command, row.calibration_flagfile, row.where, error)) return false;
  if (!SetScenarioFlags(row.calibration, row.where, error)) return false;
  std::string why;
  bool bad_data = false;
  if (!ScenarioFromFlags(out, &why, &bad_data)) {
    *error = row.where + ": calibration: " + why;
    return false;
  }
  return true;
}

bool RowScenarioOf(const RowFlags& row, ScenarioOptions* out, std::string* error) {
  gflags::FlagSaver saver;  // the overrides apply to this row only
  if (!SetScenarioFlags(row.scenario, row.where, error)) return false;
  std::string why;
  bool bad_data = false;
  if (!ScenarioFromFlags(out, &why, &bad_data)) {
    *error = row.where + ": " + why;
    return false;
  }
  return true;
}

bool SeriesRowsFromFlags(const std::string& command,
                         const std::vector<io::RowSpec>& specs,
                         const std::string& rows_path, std::vector<SeriesRow>* rows,
                         std::string* error) {
  rows->clear();
  for (const io::RowSpec& spec : specs) {
    RowFlags flags;
    if (!SplitRowFlags(spec, rows_path, &flags, error)) return false;
    SeriesRow row;
    row.name = spec.name;
    row.n_l = spec.n_l;
    for (const std::string& flag : spec.flags)
      row.scenario_key += (row.scenario_key.empty() ? "" : " ") + flag;
    if (!flags.calibration_flagfile.empty()) {
      ScenarioOptions calibration;
      if (!CalibrationScenarioOf(command, flags, &calibration, error)) return false;
      row.calibration = calibration;
    }
    if (!RowScenarioOf(flags, &row.scenario, error)) return false;
    rows->push_back(std::move(row));
  }
  return true;
}

}  // namespace boresight::app
