#include "command_test_util.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace boresight::testing {

std::string ScratchPath(const std::string& prefix, const std::string& name) {
  static std::map<std::string, std::string> roots;
  auto it = roots.find(prefix);
  if (it == roots.end()) {
    const std::string r = ::testing::TempDir() + "/" + prefix + "_" + std::to_string(::getpid());
    std::filesystem::remove_all(r);
    std::filesystem::create_directories(r);
    it = roots.emplace(prefix, r).first;
  }
  return it->second + "/" + name;
}

int RunBoresight(const std::string& args) {
  const std::string cmd = std::string(BORESIGHT_BINARY) + " " + args + " >/dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string ReadWhole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace boresight::testing
