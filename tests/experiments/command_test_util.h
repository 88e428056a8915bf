// Shared set-up of the end-to-end tests of experiment, merge and plan: a scratch folder
// per test executable, the real executable run through the shell, whole files read back.
#ifndef BORESIGHT_TESTS_EXPERIMENTS_COMMAND_TEST_UTIL_H_
#define BORESIGHT_TESTS_EXPERIMENTS_COMMAND_TEST_UTIL_H_

#include <string>

namespace boresight::testing {

// `name` under a folder made once per process (emptied first), `prefix` naming it.
std::string ScratchPath(const std::string& prefix, const std::string& name);

// Runs `BORESIGHT_BINARY args` with its output discarded; its exit code, -1 on a signal.
int RunBoresight(const std::string& args);

// The whole file ("" when it cannot be read).
std::string ReadWhole(const std::string& path);

}  // namespace boresight::testing

#endif  // BORESIGHT_TESTS_EXPERIMENTS_COMMAND_TEST_UTIL_H_
