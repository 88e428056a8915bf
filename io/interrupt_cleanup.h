// SIGINT / SIGTERM / SIGHUP leave all of an output or none of it: the signals are
// blocked in every thread and taken by one watcher thread (sigwait), which removes the
// temporary directories of every open OutputDir, prints one line saying what is on disk
// and exits with 128 + signal. Doing the cleanup in an ordinary thread, not a signal
// handler, keeps it free of async-signal-safety traps. A signal the parent left ignored
// (nohup's SIGHUP) stays ignored.
#ifndef BORESIGHT_IO_INTERRUPT_CLEANUP_H_
#define BORESIGHT_IO_INTERRUPT_CLEANUP_H_

#include <signal.h>

#include <functional>
#include <string>

namespace boresight::io {

// The signals the watcher takes: SIGINT, SIGTERM and SIGHUP, less those the parent left
// ignored (nohup's SIGHUP stays ignored). A child process keeps them blocked.
sigset_t InterruptSignals();

// Call once at the start of main, before any other thread exists (threads inherit the
// signal mask). Idempotent.
void InstallInterruptCleanup();

// The OutputDir registry the watcher clears (called by OutputDir itself).
// CreateTemporaryDir makes the directory and registers it as one step for the watcher
// (it either removes the directory or sees it never made), false with errno set when
// mkdir fails; a directory registered first and made after would outlive a watcher that
// ran in between.
bool CreateTemporaryDir(const std::string& path);
void UnregisterTemporaryDir(const std::string& path);

// Runs `publish` (the rename that makes `final_path` appear, whole; true on success)
// as one step for the watcher: it sees the rename either not begun (and then never
// begins: an interrupt taken meanwhile ends the process first) or done with
// `final_path` recorded as complete output, which its message then names.
bool PublishOutput(const std::string& final_path, const std::function<bool()>& publish);

// main returns through this with its exit status. It waits while the watcher handles a
// signal (which then ends the process with 128 + signal and its message), and otherwise
// retires the watcher, so that a signal taken later cannot exit with 130 while main
// exits with `status`: the exit status and the message always agree.
int FinishUninterrupted(int status);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_INTERRUPT_CLEANUP_H_
