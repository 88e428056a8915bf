// `boresight <command> [--flags]`: dispatches to a registered subcommand. Flags are
// checked before gflags sees them so that an unknown flag, or a flag that belongs to
// another command, is a usage error (exit 2) naming the flag, not gflags' exit 1.
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "apps/command.h"
#include "io/interrupt_cleanup.h"

namespace boresight::app {

std::vector<Command>& Commands() {
  static std::vector<Command> commands;
  return commands;
}

Registrar::Registrar(Command command) { Commands().push_back(std::move(command)); }

int UsageError(const std::string& command, const std::string& message) {
  std::cerr << "boresight " << command << ": " << message << "\n";
  return kExitUsage;
}

namespace {

void PrintCommands(std::ostream& out) {
  auto commands = Commands();
  std::sort(commands.begin(), commands.end(),
            [](const Command& a, const Command& b) { return a.name < b.name; });
  out << "usage: boresight <command> [--flags]   (boresight <command> --help for its "
         "flags)\n\ncommands:\n";
  for (const Command& c : commands) {
    out << "  " << c.name << std::string(c.name.size() < 12 ? 12 - c.name.size() : 1, ' ')
        << c.summary << "\n";
  }
}

bool IsSharedFlag(const gflags::CommandLineFlagInfo& info) {
  return info.filename.find("apps/common_flags.cc") != std::string::npos;
}

bool BelongsTo(const Command& command, const gflags::CommandLineFlagInfo& info) {
  if (IsSharedFlag(info)) {
    for (const std::string& name : command.common_flags)
      if (name == info.name) return true;
    return false;
  }
  const std::string& filename = info.filename;
  for (const std::string& f : command.flag_files)
    if (filename.size() >= f.size() &&
        filename.compare(filename.size() - f.size(), f.size(), f) == 0)
      return true;
  return false;
}

// Flags any command accepts: gflags' own (flagfile, help...) and glog's (v, logtostderr).
bool IsCommonFlag(const gflags::CommandLineFlagInfo& info) {
  return info.filename.find("apps/") == std::string::npos;
}

void PrintCommandHelp(const Command& command) {
  std::cout << "usage: " << command.usage << "\n" << command.summary << "\n\nflags:\n";
  std::vector<gflags::CommandLineFlagInfo> flags;
  gflags::GetAllFlags(&flags);
  for (const auto& f : flags) {
    if (!BelongsTo(command, f)) continue;
    std::cout << "  --" << f.name << " (" << f.description << ")\n      type: " << f.type
              << "  default: " << (f.default_value.empty() ? "\"\"" : f.default_value)
              << "\n";
  }
}

// Checks every --name[=value] of argv (not flagfile contents: gflags checks those).
int CheckFlags(const Command& command, int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "--") break;
    if (arg.rfind("-", 0) != 0) {
      return UsageError(command.name, "expected a flag --name=value, found '" + arg + "'");
    }
    arg = arg.substr(arg.rfind("--", 0) == 0 ? 2 : 1);
    std::string name = arg.substr(0, arg.find('='));
    gflags::CommandLineFlagInfo info;
    // --noNAME negates a bool NAME; any other unknown name is reported as written.
    if (!gflags::GetCommandLineFlagInfo(name.c_str(), &info) && name.rfind("no", 0) == 0 &&
        gflags::GetCommandLineFlagInfo(name.substr(2).c_str(), &info) && info.type == "bool")
      name = name.substr(2);
    if (!gflags::GetCommandLineFlagInfo(name.c_str(), &info)) {
      return UsageError(command.name, "unknown flag --" + name + " (see boresight " +
                                          command.name + " --help)");
    }
    if (!IsCommonFlag(info) && !BelongsTo(command, info)) {
      return UsageError(command.name, "flag --" + name + " does not apply to '" +
                                          command.name + "' (see boresight " +
                                          command.name + " --help)");
    }
    // gflags would reject a bad number itself, but with exit 1 and its own wording.
    // Setting the value now is harmless (the parse sets it again); strings are skipped
    // because --flagfile=F would read F here.
    const size_t eq = arg.find('=');
    if (eq != std::string::npos && info.type != "string" &&
        gflags::SetCommandLineOption(name.c_str(), arg.substr(eq + 1).c_str()).empty()) {
      return UsageError(command.name, "--" + name + ": expected " +
                                          (info.type[0] == 'i' ? "an " : "a ") + info.type +
                                          " value, found '" + arg.substr(eq + 1) + "'");
    }
  }
  return kExitOk;
}

}  // namespace
}  // namespace boresight::app

int main(int argc, char** argv) {
  using namespace boresight::app;
  // Before any thread starts: interrupted runs remove their temporary output.
  boresight::io::InstallInterruptCleanup();
  FLAGS_logtostderr = true;
  // Milestones (INFO) only on request (--minloglevel=0 or -v=N): by default stderr carries
  // warnings and the one-line error a script can rely on.
  FLAGS_minloglevel = 1;
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0 ||
      std::strcmp(argv[1], "help") == 0) {
    PrintCommands(argc < 2 ? std::cerr : std::cout);
    return argc < 2 ? kExitUsage : kExitOk;
  }
  const std::string name = argv[1];
  const Command* command = nullptr;
  for (const Command& c : Commands())
    if (c.name == name) command = &c;
  if (command == nullptr) {
    // One line, as for every usage error; the list is one --help away.
    std::cerr << "boresight: unknown command '" << name << "' (see boresight --help)\n";
    return kExitUsage;
  }
  // argv without the command name, for gflags.
  std::vector<char*> args(argv, argv + argc);
  args.erase(args.begin() + 1);
  int n = static_cast<int>(args.size());
  for (int i = 1; i < n; ++i) {
    if (std::strcmp(args[i], "--help") == 0 || std::strcmp(args[i], "--helpfull") == 0 ||
        std::strcmp(args[i], "-h") == 0) {
      PrintCommandHelp(*command);
      return kExitOk;
    }
  }
  if (int rc = CheckFlags(*command, n, args.data()); rc != kExitOk) return rc;
  gflags::SetUsageMessage(command->usage);
  char** data = args.data();
  gflags::ParseCommandLineFlags(&n, &data, /*remove_flags=*/true);
  if (n > 1) return UsageError(name, std::string("unexpected argument '") + data[1] + "'");
  google::InitGoogleLogging(argv[0]);
  return command->run();
}
