// The registry of open temporary output directories and of the outputs already
// published, and the sigwait watcher thread that acts on SIGINT/SIGTERM/SIGHUP. One
// mutex orders the watcher against every publishing rename: whichever takes it first
// decides the outcome, and the watcher keeps it until _exit, so no rename starts after
// the cleanup has begun and the message can say exactly what is on disk.
#include "io/interrupt_cleanup.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace boresight::io {
namespace {

struct WatcherState {
  std::mutex mutex;
  std::vector<std::string> temporaries;  // open OutputDir temporaries, to remove
  std::vector<std::string> published;    // outputs renamed into place, whole
  bool finished = false;                 // main is returning; signals change nothing
  int stderr_fd = STDERR_FILENO;         // the watcher's own copy of stderr
};

// Never destroyed: the watcher may still use it while another thread's exit() runs
// the static destructors.
WatcherState& State() {
  static WatcherState* state = new WatcherState;
  return *state;
}

const char* SignalName(int sig) {
  switch (sig) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    case SIGHUP:
      return "SIGHUP";
    default:
      return "?";
  }
}

// README.md ("Exit codes") quotes both forms; scripts may match them.
std::string InterruptMessage(int sig, const std::vector<std::string>& published) {
  std::string line = "boresight: interrupted by signal " + std::to_string(sig) + " (" +
                     SignalName(sig) + ")";
  if (published.empty()) return line + ": no output written\n";
  line += " after the output was complete: ";
  for (size_t i = 0; i < published.size(); ++i)
    line += (i > 0 ? ", " : "") + published[i];
  return line + (published.size() == 1 ? " is whole\n" : " are whole\n");
}

// remove_all, repeated while the tree is still there: a thread still writing may add an
// entry after remove_all listed a directory, and then the directory's rmdir fails.
// Once the top directory is gone nothing can be created under it again (every writer
// opens by a path through it).
void RemoveTree(const std::string& dir) {
  namespace fs = std::filesystem;
  for (int attempt = 0; attempt < 200; ++attempt) {
    std::error_code ec;
    fs::remove_all(dir, ec);
    if (fs::symlink_status(dir, ec).type() == fs::file_type::not_found) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

void WriteAll(int fd, const std::string& text) {
  for (size_t done = 0; done < text.size();) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n <= 0) return;  // nothing better to do on the way out
    done += static_cast<size_t>(n);
  }
}

void Watch(sigset_t set) {
  int sig = 0;
  if (sigwait(&set, &sig) != 0) return;
  WatcherState& state = State();
  // Held until _exit: PublishOutput cannot rename anything from here on.
  std::unique_lock<std::mutex> lock(state.mutex);
  if (state.finished) return;  // main is past its last output and exits with its status
  // Other threads keep running until _exit and may fail on the temporaries vanishing
  // under them; their error lines would contradict the one line that says what
  // happened, so from now on only the watcher's copy of stderr reaches the user.
  if (state.stderr_fd != STDERR_FILENO) {
    const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (null >= 0) ::dup2(null, STDERR_FILENO);
  }
  for (const std::string& dir : state.temporaries) RemoveTree(dir);
  WriteAll(state.stderr_fd, InterruptMessage(sig, state.published));
  _exit(128 + sig);
}

}  // namespace

// The signals to watch: SIGINT, SIGTERM and SIGHUP, less those the parent left ignored
// (nohup ignores SIGHUP, a script's background job SIGINT): blocked and taken by
// sigwait they would end the run after all.
sigset_t InterruptSignals() {
  sigset_t set;
  sigemptyset(&set);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction action;
    if (sigaction(sig, nullptr, &action) == 0 && action.sa_handler == SIG_IGN) continue;
    sigaddset(&set, sig);
  }
  return set;
}

void InstallInterruptCleanup() {
  static std::once_flag once;
  std::call_once(once, [] {
    // Close-on-exec, so that a child (gnuplot) does not hold it.
    const int copy = ::fcntl(STDERR_FILENO, F_DUPFD_CLOEXEC, 3);
    if (copy >= 0) State().stderr_fd = copy;
    const sigset_t set = InterruptSignals();
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
    std::thread(Watch, set).detach();
  });
}

bool CreateTemporaryDir(const std::string& path) {
  WatcherState& state = State();
  // Blocks for good when the watcher has begun (as PublishOutput does).
  std::lock_guard<std::mutex> lock(state.mutex);
  if (::mkdir(path.c_str(), 0777) != 0) return false;
  state.temporaries.push_back(path);
  return true;
}

void UnregisterTemporaryDir(const std::string& path) {
  WatcherState& state = State();
  std::lock_guard<std::mutex> lock(state.mutex);
  auto& dirs = state.temporaries;
  dirs.erase(std::remove(dirs.begin(), dirs.end(), path), dirs.end());
}

bool PublishOutput(const std::string& final_path, const std::function<bool()>& publish) {
  WatcherState& state = State();
  // Blocks for good when the watcher has begun: its _exit then ends this thread too.
  std::lock_guard<std::mutex> lock(state.mutex);
  if (!publish()) return false;
  state.published.push_back(final_path);
  return true;
}

int FinishUninterrupted(int status) {
  WatcherState& state = State();
  std::lock_guard<std::mutex> lock(state.mutex);
  state.finished = true;
  return status;
}

}  // namespace boresight::io
