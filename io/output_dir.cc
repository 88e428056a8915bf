// The temporary sibling lives in the same parent so Commit() is one rename(2) on one
// file system: readers of DIR see nothing or everything. renameat2(RENAME_NOREPLACE)
// keeps a DIR created meanwhile by someone else (plain rename would replace an empty one).
// The rename runs through PublishOutput, so an interrupt sees it undone or done, never
// racing it. Temporaries of runs killed outright (SIGKILL) are swept by the next Open.
#include "io/output_dir.h"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <vector>

#include "io/interrupt_cleanup.h"
#include "io/text_file.h"

namespace boresight::io {
namespace fs = std::filesystem;
namespace {

// rename(2) that never replaces `to`; 0 or -1 with errno, as rename.
int RenameNoReplace(const std::string& from, const std::string& to) {
  int rc = ::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE);
  if (rc != 0 && (errno == EINVAL || errno == ENOSYS)) {
    // File systems without RENAME_NOREPLACE: check, then rename (a small race remains).
    std::error_code ec;
    if (fs::exists(to, ec)) {
      errno = EEXIST;
    } else {
      rc = ::rename(from.c_str(), to.c_str());
    }
  }
  return rc;
}

// Linux's NAME_MAX: the longest name a directory entry holds, in bytes.
constexpr size_t kMaxNameBytes = 255;
constexpr char kTempInfix[] = ".tmp-";
constexpr size_t kMaxPidDigits = 10;  // INT_MAX has 10 digits

// The name of `name`'s temporary sibling up to its pid: "name.tmp-" when a pid fits after
// it within kMaxNameBytes; else the name's first bytes, '~' and a hash of the whole name
// (so that long names sharing a beginning keep apart). Deterministic, so that the next
// run's RemoveStaleTemporaries finds a killed run's temporary.
std::string TemporaryPrefix(const std::string& name) {
  const size_t infix = sizeof(kTempInfix) - 1;
  if (name.size() + infix + kMaxPidDigits <= kMaxNameBytes) return name + kTempInfix;
  uint64_t hash = 14695981039346656037ull;  // FNV-1a, 64 bits
  for (const unsigned char c : name) hash = (hash ^ c) * 1099511628211ull;
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(hash));
  const size_t keep = kMaxNameBytes - infix - kMaxPidDigits - 1 - 16;
  return name.substr(0, keep) + "~" + hex + kTempInfix;
}

// `clean` (no trailing '/') with its last component replaced by `name`, spelled as given.
std::string Sibling(const std::string& clean, const std::string& name) {
  const size_t slash = clean.rfind('/');
  return (slash == std::string::npos ? std::string() : clean.substr(0, slash + 1)) + name;
}

// The pid of a temporary's name suffix as Open writes it (std::to_string of a positive
// pid: digits, no sign, no leading zero); false for anything else.
bool ParsePid(const std::string& digits, pid_t* pid) {
  if (digits.empty() || digits.size() > 10 || digits[0] == '0') return false;
  long long value = 0;
  for (char c : digits) {
    if (c < '0' || c > '9') return false;
    value = value * 10 + (c - '0');
  }
  if (value > INT_MAX) return false;
  *pid = static_cast<pid_t>(value);
  return true;
}

// Removes the siblings `clean`.tmp-<pid> whose process is gone (a run ended by SIGKILL,
// a crash or a power cut leaves its temporary behind) and names them on stderr. Only
// what Open itself creates is touched: the exact name, a real directory (not a link to
// one) of our own user. A process that exists, or one we may not signal (EPERM: another
// user's), keeps its temporary; so does one whose pid was reused meanwhile, which only
// delays its removal. A pid of another pid namespace sharing the folder cannot be told
// apart and would be taken for gone.
void RemoveStaleTemporaries(const std::string& clean, const fs::path& parent) {
  const std::string prefix = TemporaryPrefix(fs::path(clean).filename().string());
  std::error_code ec;
  fs::directory_iterator it(parent, ec);
  if (ec) return;  // Open reports an unusable parent itself
  std::vector<std::string> removed;
  for (const fs::directory_entry& entry : it) {
    const std::string name = entry.path().filename().string();
    pid_t pid = 0;
    if (name.compare(0, prefix.size(), prefix) != 0 ||
        !ParsePid(name.substr(prefix.size()), &pid) || pid == ::getpid())
      continue;
    // Spelled as --out was (no "./" added), as the line on stderr names it.
    const std::string path = Sibling(clean, name);
    struct stat st;
    if (::lstat(path.c_str(), &st) != 0 || !S_ISDIR(st.st_mode) ||
        st.st_uid != ::geteuid())
      continue;
    if (::kill(pid, 0) == 0 || errno != ESRCH) continue;
    // remove_all deletes symbolic links inside, never what they point to.
    fs::remove_all(path, ec);
    if (!ec) removed.push_back(path + " (pid " + std::to_string(pid) + ")");
  }
  if (removed.empty()) return;
  std::string line = "boresight: removed stale temporary output of runs that are gone: ";
  for (size_t i = 0; i < removed.size(); ++i) line += (i > 0 ? ", " : "") + removed[i];
  std::fprintf(stderr, "%s\n", line.c_str());
  std::fflush(stderr);
}

}  // namespace

std::string CommittedName(const std::string& label) {
  const std::string kMark = kTempInfix;
  for (size_t at = label.find(kMark); at != std::string::npos;
       at = label.find(kMark, at + 1)) {
    size_t end = at + kMark.size();
    while (end < label.size() && label[end] >= '0' && label[end] <= '9') ++end;
    if (end > at + kMark.size() && end < label.size() && label[end] == '/')
      return label.substr(0, at) + label.substr(end);
  }
  return label;
}

OutputDir::~OutputDir() {
  if (!committed_ && !temp_dir_.empty()) {
    std::error_code ec;
    fs::remove_all(temp_dir_, ec);  // best effort: nothing to report to from here
    UnregisterTemporaryDir(temp_dir_);
  }
}

bool OutputDir::Open(const std::string& final_dir, std::string* error) {
  if (!temp_dir_.empty()) {
    *error = final_dir + ": expected an unused OutputDir, found one already open for " +
             final_dir_;
    return false;
  }
  std::string clean = final_dir;
  while (clean.size() > 1 && clean.back() == '/') clean.pop_back();
  if (clean.empty()) {
    *error = "expected an output directory path, found an empty one";
    return false;
  }
  // Said before any system call would say "File name too long" about the temporary.
  for (const fs::path& part : fs::path(clean)) {
    if (part.native().size() <= kMaxNameBytes) continue;
    *error = clean + ": expected a file name of at most " +
             std::to_string(kMaxNameBytes) + " bytes, found " +
             std::to_string(part.native().size());
    return false;
  }
  const std::string name = fs::path(clean).filename().string();
  const size_t max_path = PATH_MAX - 1 - (sizeof(kTempInfix) - 1) - kMaxPidDigits;
  if (clean.size() > max_path) {
    *error = clean.substr(0, 40) + "...: expected a path of at most " +
             std::to_string(max_path) +
             " bytes (PATH_MAX less the temporary's suffix), " + "found " +
             std::to_string(clean.size());
    return false;
  }
  std::error_code ec;
  if (fs::symlink_status(clean, ec).type() != fs::file_type::not_found) {
    *error = clean + ": expected a directory that does not exist yet, found one "
             "(refusing to overwrite it)";
    return false;
  }
  fs::path parent = fs::path(clean).parent_path();
  if (parent.empty()) parent = ".";
  if (!fs::is_directory(parent, ec)) {
    const bool exists = fs::exists(parent, ec);
    *error = clean + ": expected an existing parent directory " + parent.string() +
             (exists ? ", found a file" : ", found none");
    return false;
  }
  RemoveStaleTemporaries(clean, parent);
  const std::string temp =
      Sibling(clean, TemporaryPrefix(name) + std::to_string(::getpid()));
  // A temporary with our pid can only be left over from a crashed run (pids repeat, e.g.
  // in containers): it is ours to remove.
  fs::remove_all(temp, ec);
  // Made and registered in one step, so that no signal can leave it behind.
  if (!CreateTemporaryDir(temp)) {
    *error = clean + ": expected a writable parent directory " + parent.string() +
             ", found " + std::strerror(errno);
    return false;
  }
  final_dir_ = clean;
  temp_dir_ = temp;
  committed_ = false;
  return true;
}

bool OutputDir::CheckCreatable(const std::string& final_dir, std::string* error) {
  OutputDir probe;  // its destructor removes the temporary again
  return probe.Open(final_dir, error);
}

bool OutputDir::Commit(std::string* error) {
  if (temp_dir_.empty() || committed_) {
    *error = final_dir_ + ": expected an open, uncommitted output directory, found " +
             (committed_ ? "it committed already" : "none open");
    return false;
  }
  int rename_errno = 0;
  if (!PublishOutput(final_dir_, [&] {
        if (RenameNoReplace(temp_dir_, final_dir_) == 0) return true;
        rename_errno = errno;
        return false;
      })) {
    *error = final_dir_ + ": expected to rename " + temp_dir_ + " to it, found " +
             std::strerror(rename_errno);
    return false;
  }
  committed_ = true;
  // Until here an interrupt would remove_all the temporary's name, which no longer
  // exists: harmless.
  UnregisterTemporaryDir(temp_dir_);
  return true;
}

bool WriteNewFile(const std::string& path, const std::string& content,
                  std::string* error) {
  std::error_code ec;
  if (path.empty() || path.back() == '/') {
    *error = "'" + path + "': expected a file name, found " +
             (path.empty() ? "an empty one" : "a directory path");
    return false;
  }
  if (fs::symlink_status(path, ec).type() != fs::file_type::not_found) {
    *error = path +
             ": expected a file that does not exist yet, found one (refusing to "
             "overwrite it)";
    return false;
  }
  // The temporary directory is the sibling path.tmp-<pid>; the file is written inside
  // it under its own name and moved out, and the (then empty) directory removed.
  OutputDir temp;
  if (!temp.Open(path, error)) return false;
  const std::string inside = temp.path() + "/" + fs::path(path).filename().string();
  if (!WriteTextFile(inside, content, error)) return false;
  int rename_errno = 0;
  if (!PublishOutput(path, [&] {
        if (RenameNoReplace(inside, path) == 0) return true;
        rename_errno = errno;
        return false;
      })) {
    *error = path + ": expected to rename " + inside + " to it, found " +
             std::strerror(rename_errno);
    return false;
  }
  return true;
}

}  // namespace boresight::io
