// The registry of open temporary output directories and the sigwait watcher thread
// that removes them on SIGINT/SIGTERM/SIGHUP.
#include "io/interrupt_cleanup.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <thread>
#include <vector>

namespace boresight::io {
namespace {

std::mutex& RegistryMutex() {
  static std::mutex m;
  return m;
}

std::vector<std::string>& Registry() {
  static std::vector<std::string> dirs;
  return dirs;
}

sigset_t Signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGHUP);
  return set;
}

void Watch() {
  const sigset_t set = Signals();
  int sig = 0;
  if (sigwait(&set, &sig) != 0) return;
  {
    std::lock_guard<std::mutex> lock(RegistryMutex());
    for (const std::string& dir : Registry()) {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    }
  }
  std::fprintf(stderr, "boresight: interrupted by signal %d; no output written\n", sig);
  std::fflush(stderr);
  _exit(128 + sig);
}

}  // namespace

void InstallInterruptCleanup() {
  static std::once_flag once;
  std::call_once(once, [] {
    const sigset_t set = Signals();
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
    std::thread(Watch).detach();
  });
}

void RegisterTemporaryDir(const std::string& path) {
  std::lock_guard<std::mutex> lock(RegistryMutex());
  Registry().push_back(path);
}

void UnregisterTemporaryDir(const std::string& path) {
  std::lock_guard<std::mutex> lock(RegistryMutex());
  auto& dirs = Registry();
  dirs.erase(std::remove(dirs.begin(), dirs.end(), path), dirs.end());
}

}  // namespace boresight::io
