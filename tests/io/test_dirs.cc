// Paths of the test data sets and scratch directories for the io tests.
#include "tests/io/test_dirs.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace boresight::io::testing {
namespace fs = std::filesystem;

std::string DataDir() { return std::string(BORESIGHT_SOURCE_DIR) + "/tests/data"; }

ScratchDir::ScratchDir(const std::string& name) {
  path_ = ::testing::TempDir() + "boresight_io_" + std::to_string(::getpid()) + "_" + name;
  fs::remove_all(path_);
  fs::create_directories(path_);
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

void MakeOverlaySet(const std::string& overlay_dir, const std::string& dest) {
  std::string base = "good";
  if (!overlay_dir.empty()) {
    std::ifstream base_file(overlay_dir + "/base.txt");
    if (base_file && !std::getline(base_file, base))
      ADD_FAILURE() << overlay_dir << "/base.txt: expected a set name, found nothing";
  }
  fs::copy(DataDir() + "/" + base, dest, fs::copy_options::recursive);
  if (overlay_dir.empty()) return;
  for (const auto& entry : fs::recursive_directory_iterator(overlay_dir)) {
    if (!entry.is_regular_file()) continue;
    const fs::path rel = fs::relative(entry.path(), overlay_dir);
    if (rel == "expected_error.txt" || rel == "remove.txt" || rel == "base.txt") continue;
    fs::create_directories((fs::path(dest) / rel).parent_path());
    fs::copy_file(entry.path(), fs::path(dest) / rel, fs::copy_options::overwrite_existing);
  }
  std::ifstream remove(overlay_dir + "/remove.txt");
  for (std::string line; std::getline(remove, line);)
    if (!line.empty()) fs::remove(fs::path(dest) / line);
}

std::string ReadWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void WriteWholeFile(const std::string& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary);
  out << content;
}

}  // namespace boresight::io::testing
