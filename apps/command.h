// The `boresight` command's subcommands. Each lives in apps/cmd_<name>.cc with its
// flags (gflags only in apps/), and registers itself with a static Registrar so main.cc
// needs no list. Exit codes: 0 ok, 1 bad data or failed run, 2 bad usage.
#ifndef BORESIGHT_APPS_COMMAND_H_
#define BORESIGHT_APPS_COMMAND_H_

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace boresight::app {

constexpr int kExitOk = 0;
constexpr int kExitBadData = 1;
constexpr int kExitUsage = 2;

struct Command {
  std::string name;
  std::string summary;  // one line for `boresight --help`
  std::string usage;    // e.g. "boresight validate --dataset=DIR"
  // Files whose flags belong to this command (matched against gflags' filename).
  std::vector<std::string> flag_files;
  // Names of the flags defined outside flag_files that this command accepts: the shared
  // ones (apps/common_flags.h), or one another command's file defines with the same
  // meaning (camera takes the scenario's --pixel_m). With "out", main.cc refuses an
  // --out that exists or cannot be created before run() starts.
  std::vector<std::string> common_flags;
  // The command's own defaults for such borrowed flags (name, value), set before the
  // command line is read, so that its --help shows them: {"pixel_m", "0"} = required.
  std::vector<std::pair<std::string, std::string>> flag_defaults{};
  // --out names a file the command writes (whole or not at all), not a directory.
  bool out_is_file = false;
  std::function<int()> run;  // runs after flags are parsed and checked
};

std::vector<Command>& Commands();

struct Registrar {
  explicit Registrar(Command command);
};

// Prints "boresight <cmd>: <message>" on stderr and returns kExitUsage.
int UsageError(const std::string& command, const std::string& message);

// Reads the flagfile `path` exactly as --flagfile=path is read for `command` (nested
// flagfiles, every line checked; main.cc) and sets its flags in file order: callers hold
// a gflags::FlagSaver when the flags are for one part only (a rows file's
// --calibration.flagfile). False with *error = "F:LINE: expected ..., found ..." (or
// "where: ..." for the file itself).
bool ApplyFlagfile(const std::string& command, const std::string& path,
                   const std::string& where, std::string* error);

}  // namespace boresight::app

#endif  // BORESIGHT_APPS_COMMAND_H_
