// SIGINT / SIGTERM / SIGHUP leave no partial output: the signals are blocked in every
// thread and taken by one watcher thread (sigwait), which removes the temporary
// directories of every open OutputDir and exits with 128 + signal. Doing the cleanup in
// an ordinary thread, not a signal handler, keeps it free of async-signal-safety traps.
#ifndef BORESIGHT_IO_INTERRUPT_CLEANUP_H_
#define BORESIGHT_IO_INTERRUPT_CLEANUP_H_

#include <string>

namespace boresight::io {

// Call once at the start of main, before any other thread exists (threads inherit the
// signal mask). Idempotent.
void InstallInterruptCleanup();

// The OutputDir registry the watcher clears (called by OutputDir itself).
void RegisterTemporaryDir(const std::string& path);
void UnregisterTemporaryDir(const std::string& path);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_INTERRUPT_CLEANUP_H_
