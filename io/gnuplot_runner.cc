// fork + exec rather than std::system: no shell parses the directory name. The child
// unblocks every signal but the interrupt watcher's (SIGINT, SIGTERM, SIGHUP, blocked in
// this process): were a Ctrl-C to kill gnuplot, this process could go on to commit a
// report saying the plot failed before its watcher acted, a whole output that is not the
// run's. So the watcher alone decides; a gnuplot it outlives ends within its plot,
// writing into the removed temporary fails.
#include "io/gnuplot_runner.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <sstream>

#include "io/interrupt_cleanup.h"

namespace boresight::io {

std::string GnuplotString(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'') out += "''";
    else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) out += '?';
    else out += c;
  }
  return out + "'";
}

bool GnuplotAvailable() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string d; std::getline(dirs, d, ':');)
    if (!d.empty() && access((d + "/gnuplot").c_str(), X_OK) == 0) return true;
  return false;
}

bool RunGnuplot(const std::string& dir, const std::string& script) {
  const pid_t pid = fork();
  if (pid < 0) return false;
  if (pid == 0) {
    // Everything but the watcher's own signals (async-signal-safe calls only).
    const sigset_t watched = InterruptSignals();
    sigset_t others;
    sigfillset(&others);
    for (int sig = 1; sig < NSIG; ++sig)
      if (sigismember(&watched, sig) == 1) sigdelset(&others, sig);
    sigprocmask(SIG_UNBLOCK, &others, nullptr);
    const int null = open("/dev/null", O_WRONLY);
    if (null >= 0) {
      dup2(null, STDOUT_FILENO);
      dup2(null, STDERR_FILENO);
    }
    if (chdir(dir.c_str()) != 0) _exit(127);
    execlp("gnuplot", "gnuplot", script.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return false;
  }
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

std::string DrawnPlotName(const std::string& dir, const std::string& stem,
                          bool run_gnuplot, std::vector<std::string>* files) {
  if (!run_gnuplot) return "`" + stem + ".dat`/`.gp`";
  if (!RunGnuplot(dir, stem + ".gp")) return "`" + stem + ".gp` (gnuplot failed on it)";
  files->push_back(stem + ".png");
  return "`" + stem + ".png`";
}

}  // namespace boresight::io
