// The flags of one line of a rows file (io::RowSpec: NAME N_L [--flag=value ...]), as the
// experiment reads them: the row's overrides of the flagfile's scenario, and for a
// geo-referencing row the calibration before it (--calibration.flagfile=FILE, relative to
// the rows file's folder, and --calibration.NAME=value overrides of that file). Used by
// `plan --row=NAME` so that a planned row is the experiment's row.
#ifndef BORESIGHT_APPS_ROW_FLAGS_H_
#define BORESIGHT_APPS_ROW_FLAGS_H_

#include <string>
#include <vector>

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

}  // namespace boresight::app

#endif  // BORESIGHT_APPS_ROW_FLAGS_H_
