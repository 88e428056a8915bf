// `boresight <command> [--flags]`: dispatches to a registered subcommand. Flags are
// checked before gflags sees them so that an unknown flag, or a flag that belongs to
// another command, is a usage error (exit 2) naming the flag, not gflags' exit 1. Every
// --flagfile=F is read here too and replaced by its flags, each checked the same way and
// reported as F:LINE (gflags itself ignores unknown flags in a flagfile and dies on a bad
// value with its own wording). A command that writes --out has it checked before it runs.
// `boresight --version` prints "boresight <project(VERSION)>" (boresight/version.h).
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "apps/command.h"
#include "apps/common_flags.h"
#include "apps/flag_ranges.h"
#include "apps/log_filter.h"
#include "boresight/version.h"
#include "io/interrupt_cleanup.h"
#include "io/output_dir.h"

DECLARE_string(flagfile);  // gflags' own; set here after parsing, see ExpandFlags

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

// The flags every command takes (gflags' and glog's own), in both help texts. Indented
// by four so that a "  --name" line of `<command> --help` is always the command's flag.
void PrintGlobalFlags(std::ostream& out) {
  out << "global flags (every command):\n"
         "    --flagfile=F     read flags from F, one --name=value a line (# comments);\n"
         "                     a bad line is F:LINE, exit 2\n"
         "    --minloglevel=N  stderr from level N: 0 adds progress milestones\n"
         "                     (default 1: warnings and errors only)\n"
         "    -v=N             detail on stderr (VLOG), 1 or more\n"
         "    --help, --version\n"
         "  A value follows '=' in the same argument (--solver=fuzzy, not --solver\n"
         "  fuzzy); a bool may also be --name or --noname.\n";
}

void PrintCommands(std::ostream& out) {
  auto commands = Commands();
  std::sort(commands.begin(), commands.end(),
            [](const Command& a, const Command& b) { return a.name < b.name; });
  out << "usage: boresight <command> [--flags]   (boresight <command> --help for its "
         "flags)\n       boresight --version\n\n";
  PrintGlobalFlags(out);
  out << "\ncommands:\n";
  for (const Command& c : commands) {
    out << "  " << c.name << std::string(c.name.size() < 12 ? 12 - c.name.size() : 1, ' ')
        << c.summary << "\n";
  }
}

bool IsSharedFlag(const gflags::CommandLineFlagInfo& info) {
  return info.filename.find("apps/common_flags.cc") != std::string::npos;
}

bool BelongsTo(const Command& command, const gflags::CommandLineFlagInfo& info) {
  for (const std::string& name : command.common_flags)
    if (name == info.name) return true;
  if (IsSharedFlag(info)) return false;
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
  std::cout << "\n";
  PrintGlobalFlags(std::cout);
}

// Checks one flag as written (-name, --name, --name=value, --noNAME for a bool NAME) and
// returns what is wrong with it, or "" when it is fine. A flag in a flagfile may belong
// to another command (the table flagfiles are shared by simulate, experiment and plan; a
// command ignores the flags it does not read), but it must exist and its value must
// parse. `next` is the argument after `written` on the command line (nullptr: none, or a
// flagfile line), named in the message when it looks like a value given after a space.
std::string CheckFlag(const Command& command, const std::string& written,
                      bool in_flagfile, const char* next = nullptr) {
  std::string arg = written.substr(written.rfind("--", 0) == 0 ? 2 : 1);
  const size_t eq = arg.find('=');
  std::string name = arg.substr(0, eq);
  if (name.empty()) return "expected a flag --name=value, found '" + written + "'";
  gflags::CommandLineFlagInfo info;
  // --noNAME negates a bool NAME; any other unknown name is reported as written.
  bool negated = false;
  if (!gflags::GetCommandLineFlagInfo(name.c_str(), &info) && name.rfind("no", 0) == 0 &&
      gflags::GetCommandLineFlagInfo(name.substr(2).c_str(), &info) && info.type == "bool") {
    name = name.substr(2);
    negated = true;
  }
  if (!gflags::GetCommandLineFlagInfo(name.c_str(), &info)) {
    if (in_flagfile)
      return "expected a flag of boresight (see boresight " + command.name +
             " --help), found --" + name;
    return "unknown flag --" + name + " (see boresight " + command.name + " --help)";
  }
  if (!in_flagfile && !IsCommonFlag(info) && !BelongsTo(command, info)) {
    return "flag --" + name + " does not apply to '" + command.name + "' (see boresight " +
           command.name + " --help)";
  }
  const std::string value = eq == std::string::npos ? "" : arg.substr(eq + 1);
  if (negated && eq != std::string::npos)
    return "--no" + name + ": expected no value (it means --" + name + "=false), found '" +
           value + "'";
  // gflags would take the next argument as the value (or, in a flagfile, skip the line).
  if (eq == std::string::npos && info.type != "bool") {
    // gflags' own reading would take the next argument ("--solver fuzzy"); ours does not.
    if (next != nullptr && next[0] != '-')
      return "--" + name + ": expected --" + name + "=VALUE in one argument, found '--" +
             name + " " + next + "' (write --" + name + "=" + next + ")";
    return "--" + name + ": expected --" + name + "=VALUE, found no value";
  }
  // gflags would reject a bad number itself, but with exit 1 and its own wording.
  // Setting the value now is harmless (the parse sets every flag again, in order);
  // strings are skipped because --flagfile=F or --fromenv=... would act here.
  if (eq != std::string::npos && info.type != "string" &&
      gflags::SetCommandLineOption(name.c_str(), value.c_str()).empty()) {
    return "--" + name + ": expected " + (info.type[0] == 'i' ? "an " : "a ") + info.type +
           " value, found '" + value + "'";
  }
  // The flag's range (apps/flag_ranges.h): a value is refused where it is written, so a
  // flagfile's line is named, and before any work.
  if (eq != std::string::npos)
    if (std::string why = CheckFlagValue(name, value); !why.empty()) return why;
  return "";
}

// The value of --flagfile=VALUE (or -flagfile=VALUE) in `arg`; false for any other arg.
bool FlagfileValue(const std::string& arg, std::string* value) {
  for (const char* prefix : {"--flagfile=", "-flagfile="}) {
    if (arg.rfind(prefix, 0) == 0) {
      *value = arg.substr(std::strlen(prefix));
      return true;
    }
  }
  return false;
}

// Reading flagfiles: the flags found, in order, with nested flagfiles expanded in place;
// `last` is the --flagfile value gflags would be left holding (the experiment command
// finds its .rows file from it).
struct FlagfileReader {
  const Command& command;
  std::vector<std::string> flags;
  std::string last;
  std::vector<std::string> open;  // the files being read, outermost first (cycles)
  std::ostringstream error;       // the one-line message when a Read returns false
  uintmax_t total_bytes = 0;      // read so far, over every file
  int files_read = 0;

  // Reads each file of the comma list `value` (as gflags does). `where` is "" on the
  // command line, else "F:LINE" of the nested --flagfile; relative names in a flagfile
  // are taken from that file's folder. False with the one-line message in `error`.
  bool Read(const std::string& value, const std::string& where, const std::string& folder) {
    last = value;
    const std::string at = where.empty() ? "boresight " + command.name + ": " : where + ": ";
    if (value.empty()) return true;  // gflags: --flagfile= reads nothing
    std::vector<std::string> files;
    size_t from = 0;
    for (size_t comma; from <= value.size(); from = comma + 1) {
      comma = value.find(',', from);
      if (comma == std::string::npos) comma = value.size();
      files.push_back(value.substr(from, comma - from));
      if (files.back().empty() || files.back()[0] == '-') {
        error << at << "--flagfile: expected a comma list of file names, found '" << value
                  << "'";
        return false;
      }
    }
    std::vector<std::string> resolved;
    for (const std::string& f : files)
      resolved.push_back(folder.empty() || std::filesystem::path(f).is_absolute()
                             ? f
                             : (std::filesystem::path(folder) / f).string());
    if (!where.empty()) {
      // What gflags would hold, but naming the files as they were opened.
      last.clear();
      for (const std::string& f : resolved) last += (last.empty() ? "" : ",") + f;
    }
    for (const std::string& file : resolved)
      if (!ReadFile(file, at)) return false;
    return true;
  }

  bool ReadFile(const std::string& file, const std::string& at) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(file, ec);
    const std::string key = ec ? file : canonical.string();
    if (std::find(open.begin(), open.end(), key) != open.end()) {
      error << at << "--flagfile: expected a flagfile not already being read, found "
                << file << " again (a cycle)";
      return false;
    }
    // Nesting and total size are bounded so that files naming each other many times
    // over (no cycle, but exponential) end with a message, not after hours.
    constexpr size_t kMaxDepth = 16, kMaxBytes = 1 << 20, kMaxTotalBytes = 16 << 20;
    constexpr int kMaxFiles = 10000;
    if (++files_read > kMaxFiles) {
      error << at << "--flagfile: expected at most " << kMaxFiles
            << " flagfiles read in all, found more at '" << file << "'";
      return false;
    }
    if (open.size() >= kMaxDepth) {
      error << at << "--flagfile: expected flagfiles nested at most " << kMaxDepth
            << " deep, found deeper at '" << file << "'";
      return false;
    }
    // Only a regular file: opening a FIFO (or a terminal) would wait for a writer.
    const fs::file_status status = fs::status(file, ec);
    if (ec || status.type() != fs::file_type::regular) {
      const char* found = ec || status.type() == fs::file_type::not_found ? "nothing readable"
                          : status.type() == fs::file_type::directory     ? "a directory"
                          : status.type() == fs::file_type::fifo          ? "a FIFO"
                                                                          : "a special file";
      error << at << "--flagfile: expected a readable file, found " << found << " at '"
            << file << "'";
      return false;
    }
    std::ifstream in(file, std::ios::binary);
    const uintmax_t size = fs::file_size(file, ec);
    if (!in || ec) {
      error << at << "--flagfile: expected a readable file, found nothing readable at '"
            << file << "'";
      return false;
    }
    // A flagfile is a few kB; the caps keep a huge file from eating memory.
    if (size > kMaxBytes || total_bytes + size > kMaxTotalBytes) {
      error << at << "--flagfile: expected a flagfile of at most 1 MiB (16 MiB in all), "
            << "found more in '" << file << "'";
      return false;
    }
    total_bytes += size;
    std::string text(static_cast<size_t>(size), '\0');
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    text.resize(static_cast<size_t>(in.gcount()));
    // A UTF-8 byte-order mark is not part of the first flag.
    if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
    open.push_back(key);
    const std::string folder = fs::path(file).parent_path().string();
    int line_number = 0;
    for (size_t from = 0; from < text.size();) {
      size_t end = text.find('\n', from);
      if (end == std::string::npos) end = text.size();
      std::string line = text.substr(from, end - from);
      from = end + 1;
      ++line_number;
      const std::string here = file + ":" + std::to_string(line_number);
      // Surrounding blanks (and a CRLF file's \r) are not part of the flag.
      auto blank = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
      while (!line.empty() && blank(line.back())) line.pop_back();
      size_t lead = 0;
      while (lead < line.size() && blank(line[lead])) ++lead;
      line.erase(0, lead);
      if (line.empty() || line[0] == '#') continue;
      for (char c : line) {
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t') {
          // The line is shown with '?' for its control characters, to stay one line.
          std::string shown = line.size() > 80 ? line.substr(0, 77) + "..." : line;
          for (char& s : shown)
            if (static_cast<unsigned char>(s) < 0x20) s = '?';
          error << here << ": expected a line of text, found "
                << (c == '\r' ? std::string("a carriage return (CR-only line ends?)")
                               : "control character " +
                                     std::to_string(static_cast<unsigned char>(c)))
                << " in '" << shown << "'";
          return false;
        }
      }
      // gflags would take such a line as a list of program names whose flags follow, and
      // silently skip those flags here: a typo would disable the rest of the file.
      if (line[0] != '-') {
        error << here << ": expected a flag --name=value or a # comment, found '"
              << (line.size() > 80 ? line.substr(0, 77) + "..." : line) << "'";
        return false;
      }
      std::string nested;
      if (FlagfileValue(line, &nested)) {
        if (!Read(nested, here, folder)) return false;
        continue;
      }
      if (const std::string why = CheckFlag(command, line, /*in_flagfile=*/true);
          !why.empty()) {
        error << here << ": " << why;
        return false;
      }
      flags.push_back(line);
    }
    open.pop_back();
    return true;
  }
};

// Checks every --name[=value] of argv and expands each --flagfile=F in place into F's
// flags (so later flags override earlier ones exactly as with gflags' own reading).
// `flags` gets the resulting arguments (without argv[0]), `flagfile` the value to leave in
// FLAGS_flagfile, `has_flagfile` whether there was any.
int ExpandFlags(const Command& command, int argc, char** argv, std::vector<std::string>* flags,
                std::string* flagfile, bool* has_flagfile) {
  FlagfileReader reader{command, {}, {}, {}, {}};
  *has_flagfile = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--") {
      for (; i < argc; ++i) reader.flags.push_back(argv[i]);
      break;
    }
    if (arg.rfind("-", 0) != 0) {
      return UsageError(command.name, "expected a flag --name=value, found '" + arg + "'");
    }
    std::string value;
    if (FlagfileValue(arg, &value)) {
      *has_flagfile = true;
      if (!reader.Read(value, "", "")) {
        std::cerr << reader.error.str() << "\n";
        return kExitUsage;
      }
      continue;
    }
    const char* next = i + 1 < argc ? argv[i + 1] : nullptr;
    if (const std::string why = CheckFlag(command, arg, /*in_flagfile=*/false, next);
        !why.empty())
      return UsageError(command.name, why);
    reader.flags.push_back(arg);
  }
  *flags = std::move(reader.flags);
  *flagfile = reader.last;
  return kExitOk;
}

}  // namespace

bool ApplyFlagfile(const std::string& command_name, const std::string& path,
                   const std::string& where, std::string* error) {
  const Command* command = nullptr;
  for (const Command& c : Commands())
    if (c.name == command_name) command = &c;
  if (command == nullptr) {
    *error = where + ": no command '" + command_name + "'";
    return false;
  }
  FlagfileReader reader{*command, {}, {}, {}, {}};
  if (!reader.Read(path, where, "")) {
    *error = reader.error.str();
    return false;
  }
  // Every flag was checked (its name exists, its value parses); set them in file order.
  for (const std::string& written : reader.flags) {
    std::string arg = written.substr(written.rfind("--", 0) == 0 ? 2 : 1);
    const size_t eq = arg.find('=');
    std::string name = arg.substr(0, eq), value = "true";
    if (eq != std::string::npos) {
      value = arg.substr(eq + 1);
    } else if (gflags::CommandLineFlagInfo info;
               !gflags::GetCommandLineFlagInfo(name.c_str(), &info)) {
      name = name.substr(2);  // --noNAME of a bool NAME
      value = "false";
    }
    if (gflags::SetCommandLineOption(name.c_str(), value.c_str()).empty()) {
      *error = where + ": --" + name + ": expected a valid value, found '" + value + "'";
      return false;
    }
  }
  return true;
}

namespace {

// Every spelling gflags would answer with its own help of every library's flags (and
// exit 1): --help, -help, --help=true, --helpshort, --helpfull, -h.
bool WantsHelp(const std::vector<std::string>& args) {
  for (const std::string& a : args) {
    if (a == "-h") return true;
    const std::string name = a.substr(a.rfind("--", 0) == 0 ? 2 : a.rfind("-", 0) == 0 ? 1 : 0);
    for (const char* h : {"help", "helpfull", "helpshort"})
      if (name == h || name == std::string(h) + "=true") return true;
  }
  return false;
}

// --version, -version or --version=true. gflags' own --version would print the program
// name without our version; `boresight <command> --version` answers as `boresight
// --version` does.
bool IsVersionFlag(const std::string& arg) {
  return arg == "--version" || arg == "-version" || arg == "--version=true" ||
         arg == "-version=true";
}

bool WantsVersion(const std::vector<std::string>& args) {
  return std::any_of(args.begin(), args.end(), IsVersionFlag);
}

void PrintVersion() { std::cout << "boresight " BORESIGHT_VERSION "\n"; }

// Every numeric flag's current value within its range: CheckFlag has checked each value
// written on the command line and in flagfiles; this also covers what gflags set itself
// (--fromenv, --tryfromenv), so that no command starts with a value out of range.
int CheckFlagRanges(const Command& command) {
  std::vector<gflags::CommandLineFlagInfo> flags;
  gflags::GetAllFlags(&flags);
  for (const gflags::CommandLineFlagInfo& f : flags) {
    if (f.is_default) continue;
    if (const std::string why = CheckFlagValue(f.name, f.current_value); !why.empty())
      return UsageError(command.name, why);
  }
  return kExitOk;
}

// Whether --out can be created, checked before the command's work (a long solve or
// Monte-Carlo series must not end in "cannot write"). OutputDir::Open checks again.
int CheckOut(const Command& command) {
  if (std::find(command.common_flags.begin(), command.common_flags.end(), "out") ==
          command.common_flags.end() ||
      FLAGS_out.empty())
    return kExitOk;
  std::error_code ec;
  // An error other than "not found" (a name too long, say) is OutputDir's to explain.
  if (std::filesystem::symlink_status(FLAGS_out, ec).type() !=
          std::filesystem::file_type::not_found &&
      !ec)
    return UsageError(command.name, std::string("--out: expected a ") +
                                        (command.out_is_file ? "file" : "directory") +
                                        " that does not exist yet, found " + FLAGS_out);
  // Inside the set, the output would become part of it (or replace truth/ files) and the
  // next run would read it: compared as resolved paths, so "..", "." and symbolic links
  // cannot hide it.
  const bool reads_dataset =
      std::find(command.common_flags.begin(), command.common_flags.end(), "dataset") !=
      command.common_flags.end();
  if (reads_dataset && !FLAGS_dataset.empty()) {
    const std::filesystem::path set =
        std::filesystem::weakly_canonical(FLAGS_dataset, ec);
    const std::filesystem::path out =
        ec ? std::filesystem::path() : std::filesystem::weakly_canonical(FLAGS_out, ec);
    if (!ec) {
      const auto mismatch = std::mismatch(set.begin(), set.end(), out.begin(), out.end());
      if (mismatch.first == set.end() ||
          (std::next(mismatch.first) == set.end() && mismatch.first->empty()))
        return UsageError(command.name, "--out: expected a path outside the dataset " +
                                            FLAGS_dataset + ", found " + FLAGS_out +
                                            " (inside it: writing there would change the "
                                            "set)");
    }
  }
  std::string error;
  if (!io::OutputDir::CheckCreatable(FLAGS_out, &error)) {
    std::cerr << "boresight " << command.name << ": " << error << "\n";
    return kExitBadData;
  }
  return kExitOk;
}

}  // namespace
}  // namespace boresight::app

namespace {

// main without the interrupt handling around it.
int RunCommandLine(int argc, char** argv) {
  using namespace boresight::app;
  // stderr is written by apps/log_filter.h's sink after InitGoogleLogging (an explicit
  // --logtostderr gives glog's own, unfiltered output instead).
  FLAGS_logtostderr = false;
  // Milestones (INFO) only on request (--minloglevel=0 or -v=N): by default stderr carries
  // warnings and the one-line error a script can rely on.
  FLAGS_minloglevel = 1;
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0 ||
      std::strcmp(argv[1], "help") == 0) {
    PrintCommands(argc < 2 ? std::cerr : std::cout);
    return argc < 2 ? kExitUsage : kExitOk;
  }
  if (IsVersionFlag(argv[1])) {
    PrintVersion();
    return kExitOk;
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
  // Before --help prints them and before any flag is read.
  for (const auto& [flag, value] : command->flag_defaults)
    gflags::SetCommandLineOptionWithMode(flag.c_str(), value.c_str(),
                                         gflags::SET_FLAGS_DEFAULT);
  // argv without the command name, for gflags.
  std::vector<std::string> given(argv + 2, argv + argc);
  if (WantsHelp(given)) {
    PrintCommandHelp(*command);
    return kExitOk;
  }
  if (WantsVersion(given)) {
    PrintVersion();
    return kExitOk;
  }
  std::vector<char*> raw(argv, argv + argc);
  raw.erase(raw.begin() + 1);
  std::vector<std::string> flags;
  std::string flagfile;
  bool has_flagfile = false;
  if (int rc = ExpandFlags(*command, static_cast<int>(raw.size()), raw.data(), &flags,
                           &flagfile, &has_flagfile);
      rc != kExitOk)
    return rc;
  if (WantsHelp(flags)) {  // --help inside a flagfile
    PrintCommandHelp(*command);
    return kExitOk;
  }
  if (WantsVersion(flags)) {
    PrintVersion();
    return kExitOk;
  }
  std::vector<char*> args = {argv[0]};
  for (std::string& f : flags) args.push_back(f.data());
  int n = static_cast<int>(args.size());
  gflags::SetUsageMessage(command->usage);
  char** data = args.data();
  gflags::ParseCommandLineFlags(&n, &data, /*remove_flags=*/true);
  // Set only now: gflags reads a FLAGS_flagfile set before parsing.
  if (has_flagfile) FLAGS_flagfile = flagfile;
  if (n > 1) return UsageError(name, std::string("unexpected argument '") + data[1] + "'");
  if (int rc = CheckFlagRanges(*command); rc != kExitOk) return rc;
  if (int rc = CheckOut(*command); rc != kExitOk) return rc;
  google::InitGoogleLogging(argv[0]);
  InstallStderrLogFilter();
  return command->run();
}

}  // namespace

int main(int argc, char** argv) {
  // Before any thread starts: interrupted runs remove their temporary output.
  boresight::io::InstallInterruptCleanup();
  // Every return goes through the check, so an interrupt taken on the way out cannot
  // give an exit status that disagrees with its message.
  return boresight::io::FinishUninterrupted(RunCommandLine(argc, argv));
}
