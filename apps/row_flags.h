// The flags of the lines of a rows file (io::RowSpec: NAME N_L [--flag=value ...]), read
// into data once: a row's overrides of the flagfile's scenario, and for a
// geo-referencing row the calibration before it (--calibration.flagfile=FILE, relative to
// the rows file's folder, and --calibration.NAME=value overrides of that file). The
// values are parsed by gflags itself (set under a gflags::FlagSaver, read back as a
// ScenarioOptions, restored), so a row's value means what it means on the command line;
// ba/experiment gets only the resulting SeriesRow. `plan --row=NAME` reads its row here
// too, so that a planned row is the experiment's row.
#ifndef BORESIGHT_APPS_ROW_FLAGS_H_
#define BORESIGHT_APPS_ROW_FLAGS_H_

#include <string>
#include <vector>

#include "ba/experiment/series.h"
#include "ba/sim/scenario.h"
#include "io/experiment_io.h"

namespace boresight::app {

struct RowFlags {
  std::string where;                     // "rows_path:line", for messages
  std::vector<std::string> scenario;     // "--name=value": the row's scenario overrides
  std::string calibration_flagfile;      // resolved path; empty: a calibration row
  std::vector<std::string> calibration;  // "--name=value": overrides of that flagfile
};

// False with *error ("rows_path:line: expected ..., found ...") for bad data.
bool SplitRowFlags(const io::RowSpec& spec, const std::string& rows_path, RowFlags* out,
                   std::string* error);

// Sets each scenario flag of `flags` in the current gflags values. False with *error
// naming `where` for a flag that is not a scenario flag or an invalid value.
bool SetScenarioFlags(const std::vector<std::string>& flags, const std::string& where,
                      std::string* error);

// The calibration scenario of a geo-referencing row: the current flags, then its
// flagfile (read as `command` reads a flagfile), then its overrides; the current flags
// are restored afterwards. False with *error (bad data, naming the row).
bool CalibrationScenarioOf(const std::string& command, const RowFlags& row,
                           ScenarioOptions* out, std::string* error);

// The row's scenario: the current flags with the row's overrides; the current flags are
// restored afterwards. False with *error (bad data, naming the row).
bool RowScenarioOf(const RowFlags& row, ScenarioOptions* out, std::string* error);

// Every row of `specs` (read from `rows_path`) as the series' data, in order: its name,
// N_L, scenario, the calibration before it, and its flags as written (the key of rows
// that share their runs). No error source is applied (ba/experiment/experiment_rows.h).
// False with *error (bad data) at the first row that cannot be read.
bool SeriesRowsFromFlags(const std::string& command,
                         const std::vector<io::RowSpec>& specs,
                         const std::string& rows_path, std::vector<SeriesRow>* rows,
                         std::string* error);

}  // namespace boresight::app

#endif  // BORESIGHT_APPS_ROW_FLAGS_H_
