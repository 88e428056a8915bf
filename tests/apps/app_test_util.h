// Running the real `boresight` executable from tests: exit code, stdout and stderr of a
// command line, and a fresh temporary directory per test.
#ifndef BORESIGHT_TESTS_APPS_APP_TEST_UTIL_H_
#define BORESIGHT_TESTS_APPS_APP_TEST_UTIL_H_

#include <string>

namespace boresight::testing {

struct CommandResult {
  int exit_code = -1;  // -1 when the process did not exit normally (a signal)
  std::string out, err;
};

// Runs `BORESIGHT_BINARY <args>` through /bin/sh; args are appended verbatim.
CommandResult RunBoresight(const std::string& args);

// A new empty directory under the system temporary directory, removed by the caller.
std::string MakeTempDir(const std::string& tag);

std::string ReadFile(const std::string& path);

}  // namespace boresight::testing

#endif  // BORESIGHT_TESTS_APPS_APP_TEST_UTIL_H_
