// Signals at seeded random moments of a real run (issue 12): each trial starts the
// `boresight simulate` executable, sends it SIGINT or SIGTERM after a drawn delay and
// checks that --out is either absent (with no temporary left) or complete (the files of
// an uninterrupted reference run, byte for byte: simulate is reproducible), with the exit
// status and the stderr line saying which. A third of the delays spread over the whole
// run (and 20 % past it); the writing and the moments after the rename last a
// millisecond each, less than a run's jitter, so a third each are counted from the
// temporary's creation and from its rename as the trial's inotify watch sees them. Every
// delay lies in [0, 1.2 x run duration].
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/inotify.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "app_test_util.h"

extern char** environ;

namespace boresight::testing {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// At least 200 (the issue); about 30 ms each on a 2-core machine.
constexpr int kTrials = 300;
constexpr uint64_t kScheduleSeed = 12;  // the number: any fixed value will do

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Starts the job (simulate's campaign set: seven files in two folders, ~20 ms) with
// --out=`out`, stdout and stderr into files of `log_dir`; -1 when it cannot start.
pid_t StartJob(const std::string& out, const std::string& log_dir) {
  std::vector<std::string> args = {BORESIGHT_BINARY,
                                   "simulate",
                                   "--flagfile=" + std::string(BORESIGHT_SOURCE_DIR) +
                                       "/data/experiments/table1.flags",
                                   "--object_grid=4",
                                   "--check_points=500,300,0",
                                   "--seed=1",
                                   "--out=" + out};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string out_file = log_dir + "/stdout", err_file = log_dir + "/stderr";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_file.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_file.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  // Default dispositions and no blocked signal, whatever the test runner has: a signal
  // ignored by the parent stays ignored in boresight (io/interrupt_cleanup.h).
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t signals, none;
  sigemptyset(&signals);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&signals, sig);
  sigemptyset(&none);
  posix_spawnattr_setsigdefault(&attr, &signals);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, &attr, argv.data(), environ);
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

int WaitFor(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return status;
}

// Every entry under `dir` by relative path: a file's content, "<dir>" for a folder.
std::map<std::string, std::string> Tree(const std::string& dir) {
  std::map<std::string, std::string> tree;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const std::string rel = fs::relative(entry.path(), dir).string();
    tree[rel] = entry.is_directory() ? "<dir>" : ReadFile(entry.path().string());
  }
  return tree;
}

std::vector<std::string> Names(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// When, after the start, the last temporary was created (main.cc's check creates and
// removes one first: `creates` in all), when it became --out, and when the process
// ended; seconds.
struct Timeline {
  double open_s = -1, commit_s = -1, exit_s = -1;
  int creates = 0;
};

// An inotify watch of `dir` for what the timeline records; -1 on failure.
int WatchFolder(const std::string& dir) {
  const int fd = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  if (fd >= 0 && inotify_add_watch(fd, dir.c_str(), IN_CREATE | IN_MOVED_TO) < 0) {
    close(fd);
    return -1;
  }
  return fd;
}

// Reads the pending events of `fd`: the number of temporaries created and whether out
// appeared (renamed into place).
void ReadEvents(int fd, int* creates, bool* renamed) {
  alignas(inotify_event) char buffer[4096];
  for (ssize_t n; (n = read(fd, buffer, sizeof(buffer))) > 0;) {
    for (ssize_t at = 0; at < n;) {
      const auto* event = reinterpret_cast<const inotify_event*>(buffer + at);
      const std::string name = event->len > 0 ? event->name : "";
      if ((event->mask & IN_CREATE) && name.rfind("out.tmp-", 0) == 0) ++*creates;
      if ((event->mask & IN_MOVED_TO) && name == "out") *renamed = true;
      at += static_cast<ssize_t>(sizeof(inotify_event) + event->len);
    }
  }
}

// Whether `pid` has exited, without reaping it (so its pid cannot be reused yet).
bool HasExited(pid_t pid) {
  siginfo_t info{};
  return waitid(P_PID, pid, &info, WEXITED | WNOHANG | WNOWAIT) == 0 &&
         info.si_pid == pid;
}

// One uninterrupted run in `dir`/work with its timeline; the tree of its --out and its
// stderr. False with *why when it did not succeed.
bool RunReference(const std::string& dir, Timeline* timeline,
                  std::map<std::string, std::string>* tree, std::string* err,
                  std::string* why) {
  const std::string work = dir + "/work";
  fs::create_directories(work);
  const int fd = WatchFolder(work);
  if (fd < 0) {
    *why = "inotify: " + std::string(std::strerror(errno));
    return false;
  }
  *timeline = Timeline();
  const Clock::time_point start = Clock::now();
  const pid_t pid = StartJob(work + "/out", dir);
  if (pid < 0) {
    close(fd);
    *why = "cannot start " BORESIGHT_BINARY;
    return false;
  }
  int status = 0;
  for (;;) {
    pollfd p{fd, POLLIN, 0};
    const timespec tick{0, 100000};  // 0.1 ms: the exit time's resolution
    ppoll(&p, 1, &tick, nullptr);
    const int creates = timeline->creates;
    bool renamed = false;
    ReadEvents(fd, &timeline->creates, &renamed);
    if (timeline->creates > creates) timeline->open_s = SecondsSince(start);
    if (renamed) timeline->commit_s = SecondsSince(start);
    if (waitpid(pid, &status, WNOHANG) == pid) break;
  }
  timeline->exit_s = SecondsSince(start);
  close(fd);
  *err = ReadFile(dir + "/stderr");
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    *why = "the reference run failed: " + *err;
    return false;
  }
  if (timeline->open_s < 0 || timeline->commit_s < timeline->open_s) {
    *why = "expected the temporary created, then renamed to out, found neither in order";
    return false;
  }
  *tree = Tree(work + "/out");
  fs::remove_all(work);
  return true;
}

// What a trial's delay is counted from.
enum class Anchor { kStart, kTemporary, kRename };

struct Shot {
  int signal = SIGINT;
  Anchor anchor = Anchor::kStart;
  double delay_s = 0;  // after the anchor
};

// A uniform draw in [0, 1) from the generator's 53 high bits: the same on every
// standard library, unlike std::uniform_real_distribution.
double Uniform(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// Trial k: SIGINT or SIGTERM; k % 3 == 0 over [0, 1.2 x run] from the start, 1 from the
// temporary's creation over 1.2 x the writing (some land past the commit), 2 from the
// rename over the rest of the run (the message race and the way out).
std::vector<Shot> Schedule(const Timeline& t, int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Shot> shots;
  for (int k = 0; k < n; ++k) {
    Shot shot;
    shot.signal = Uniform(rng) < 0.5 ? SIGINT : SIGTERM;
    const double u = Uniform(rng);
    switch (k % 3) {
      case 0:
        shot.delay_s = u * 1.2 * t.exit_s;
        break;
      case 1:
        shot.anchor = Anchor::kTemporary;
        shot.delay_s = u * 1.2 * (t.commit_s - t.open_s);
        break;
      default:
        shot.anchor = Anchor::kRename;
        shot.delay_s = u * (t.exit_s - t.commit_s);
        break;
    }
    shots.push_back(shot);
  }
  return shots;
}

// Waits (until `deadline`) for the anchor of `shot` in the events of `fd`: the
// `creates`-th temporary, or the rename. False when the run ended or time ran out first.
bool AwaitAnchor(int fd, Anchor anchor, int creates, pid_t pid,
                 Clock::time_point deadline) {
  int seen_creates = 0;
  bool renamed = false;
  while (Clock::now() < deadline) {
    pollfd p{fd, POLLIN, 0};
    const timespec tick{0, 1000000};
    ppoll(&p, 1, &tick, nullptr);
    ReadEvents(fd, &seen_creates, &renamed);
    if (anchor == Anchor::kTemporary ? seen_creates >= creates : renamed) return true;
    if (HasExited(pid)) return false;
  }
  return false;
}

const char* Name(int sig) { return sig == SIGINT ? "SIGINT" : "SIGTERM"; }

// What a trial ended in; the test counts each.
enum class Outcome { kFinished, kNothing, kWhole, kBeforeMain, kWrong };

// Checks one trial's status, stderr and `work` folder against the reference; *why
// says what is wrong for kWrong.
Outcome Judge(int status, int sig, const std::string& err, const std::string& work,
              const std::map<std::string, std::string>& reference,
              const std::string& reference_err, std::string* why) {
  const std::string out = work + "/out";
  const std::vector<std::string> names = Names(work);
  const bool has_out = std::find(names.begin(), names.end(), "out") != names.end();
  if (names.size() > (has_out ? 1u : 0u)) {
    *why = "expected only out in " + work + ", found " + names.back() + " as well";
    return Outcome::kWrong;
  }
  const bool complete = has_out && Tree(out) == reference;
  const std::string head =
      "boresight: interrupted by signal " + std::to_string(sig) + " (" + Name(sig) + ")";
  const std::string nothing_line = head + ": no output written\n";
  const std::string whole_line =
      head + " after the output was complete: " + out + " is whole\n";
  // The interrupt line ends stderr; before it, what the reference printed (all or part).
  auto ends_with = [&](const std::string& line) {
    return err.size() >= line.size() &&
           err.compare(err.size() - line.size(), line.size(), line) == 0 &&
           reference_err.compare(0, err.size() - line.size(), err, 0,
                                 err.size() - line.size()) == 0;
  };
  if (WIFSIGNALED(status) && WTERMSIG(status) == sig) {
    // Before main blocked the signal (the loader's part of the run): the default action.
    if (err.empty() && !has_out) return Outcome::kBeforeMain;
    *why = "killed by the signal, expected nothing written, found " +
           std::string(has_out ? "out " : "") + "stderr '" + err + "'";
    return Outcome::kWrong;
  }
  if (!WIFEXITED(status)) {
    *why = "expected an exit, found wait status " + std::to_string(status);
    return Outcome::kWrong;
  }
  const int code = WEXITSTATUS(status);
  if (code == 0) {
    if (complete && err == reference_err) return Outcome::kFinished;
    *why = std::string(
               "exit 0, expected a complete out and the reference's stderr, found ") +
           (complete  ? ""
            : has_out ? "an incomplete out, "
                      : "no out, ") +
           "stderr '" + err + "'";
    return Outcome::kWrong;
  }
  if (code != 128 + sig) {
    *why = "expected exit 0 or " + std::to_string(128 + sig) + ", found " +
           std::to_string(code) + " (stderr '" + err + "')";
    return Outcome::kWrong;
  }
  if (ends_with(nothing_line)) {
    if (!has_out) return Outcome::kNothing;
    *why = std::string("stderr says no output written, found ") +
           (complete ? "a complete" : "a partial") + " out";
    return Outcome::kWrong;
  }
  if (ends_with(whole_line)) {
    if (complete) return Outcome::kWhole;
    *why = std::string("stderr says out is whole, found ") +
           (has_out ? "a partial out" : "no out");
    return Outcome::kWrong;
  }
  *why = "exit " + std::to_string(code) + ", expected stderr to end in '" + nothing_line +
         "' or '" + whole_line + "', found '" + err + "'";
  return Outcome::kWrong;
}

TEST(InterruptScheduleTest, EverySignalLeavesNothingOrAWholeOutputAndSaysWhich) {
  const std::string base = MakeTempDir("signals");
  ASSERT_FALSE(base.empty());
  struct RemoveAtEnd {
    std::string path;
    ~RemoveAtEnd() { fs::remove_all(path); }
  } remove_at_end{base};
  // Three reference runs: their trees must agree (the byte check needs a reproducible
  // job) and the median of each time stands for the run.
  std::vector<Timeline> timelines(3);
  std::map<std::string, std::string> reference;
  std::string reference_err;
  for (size_t i = 0; i < timelines.size(); ++i) {
    std::map<std::string, std::string> tree;
    std::string err, why;
    ASSERT_TRUE(RunReference(base + "/reference", &timelines[i], &tree, &err, &why))
        << why;
    if (i == 0) {
      reference = tree;
      reference_err = err;
    }
    ASSERT_EQ(tree, reference) << "simulate is expected to be reproducible";
    ASSERT_EQ(err, reference_err);
  }
  ASSERT_GE(reference.size(), 7u) << "expected the seven files of the set and truth/";
  for (const auto& [name, content] : reference)
    ASSERT_FALSE(content.empty()) << name << " is empty in the reference run";
  auto median = [&](double Timeline::*field) {
    std::vector<double> v;
    for (const Timeline& t : timelines) v.push_back(t.*field);
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  Timeline t;
  t.open_s = median(&Timeline::open_s);
  t.commit_s = median(&Timeline::commit_s);
  t.exit_s = median(&Timeline::exit_s);
  t.creates = timelines[0].creates;

  ASSERT_GT(t.creates, 0);
  std::map<Outcome, int> count;
  int shown = 0, anchors_seen = 0;
  int by_anchor[3][5] = {};
  const std::vector<Shot> shots = Schedule(t, kTrials, kScheduleSeed);
  for (int k = 0; k < kTrials; ++k) {
    const Shot& shot = shots[k];
    const std::string trial = base + "/trial-" + std::to_string(k);
    const std::string work = trial + "/work";
    fs::create_directories(work);
    const int fd = shot.anchor == Anchor::kStart ? -1 : WatchFolder(work);
    ASSERT_TRUE(shot.anchor == Anchor::kStart || fd >= 0) << std::strerror(errno);
    Clock::time_point anchor = Clock::now();
    const pid_t pid = StartJob(work + "/out", trial);
    ASSERT_GT(pid, 0);
    if (fd >= 0) {
      // A run ten times the reference's is stuck: the signal then goes out at once.
      const Clock::time_point deadline =
          anchor + std::chrono::duration_cast<Clock::duration>(
                       std::chrono::duration<double>(10 * t.exit_s + 1.0));
      if (AwaitAnchor(fd, shot.anchor, t.creates, pid, deadline)) {
        anchor = Clock::now();
        ++anchors_seen;
      }
      close(fd);
    }
    std::this_thread::sleep_until(anchor + std::chrono::duration<double>(shot.delay_s));
    // Not yet waited for, so the pid is still this child's even when it has exited.
    kill(pid, shot.signal);
    const int status = WaitFor(pid);
    std::string why;
    const Outcome outcome = Judge(status, shot.signal, ReadFile(trial + "/stderr"), work,
                                  reference, reference_err, &why);
    ++count[outcome];
    ++by_anchor[static_cast<int>(shot.anchor)][static_cast<int>(outcome)];
    if (outcome == Outcome::kWrong && ++shown <= 5)
      ADD_FAILURE() << "trial " << k << " (" << Name(shot.signal) << " "
                    << shot.delay_s * 1e3 << " ms after the "
                    << (shot.anchor == Anchor::kStart       ? "start"
                        : shot.anchor == Anchor::kTemporary ? "temporary"
                                                            : "rename")
                    << "): " << why;
    fs::remove_all(trial);
  }
  std::printf(
      "%d trials (run %.1f ms: temporary at %.1f, commit at %.1f; %d anchors seen): %d "
      "finished first, %d interrupted with no output, %d interrupted after the output "
      "was "
      "whole, %d ended before main, %d wrong\n",
      kTrials, t.exit_s * 1e3, t.open_s * 1e3, t.commit_s * 1e3, anchors_seen,
      count[Outcome::kFinished], count[Outcome::kNothing], count[Outcome::kWhole],
      count[Outcome::kBeforeMain], count[Outcome::kWrong]);
  for (int a = 0; a < 3; ++a)
    std::printf(
        "  from the %s: finished %d, nothing %d, whole %d, before main %d, wrong %d\n",
        a == 0   ? "start"
        : a == 1 ? "temporary"
                 : "rename",
        by_anchor[a][0], by_anchor[a][1], by_anchor[a][2], by_anchor[a][3],
        by_anchor[a][4]);
  EXPECT_EQ(count[Outcome::kWrong], 0);
  // The schedule must reach both sides of the commit, or it tested little.
  EXPECT_GT(count[Outcome::kNothing], 0);
  EXPECT_GT(count[Outcome::kFinished] + count[Outcome::kWhole], 0);
}

}  // namespace
}  // namespace boresight::testing
