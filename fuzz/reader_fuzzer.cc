// One libFuzzer target per reader, compiled from this file with BORESIGHT_FUZZ_FILE (the
// file the input bytes become, inside a scratch copy of tests/data/good) and
// BORESIGHT_FUZZ_READER (which real reader reads it). The only property checked is the
// reader's contract (DESIGN.md rule 6): no crash or sanitizer report, and a rejection is
// one line that starts with the scratch set's path and says what was expected.
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "io/calibration_io.h"
#include "io/image_set_io.h"
#include "io/opencv_camera.h"
#include "io/terrain_io.h"

namespace {
namespace fs = std::filesystem;

// Values of BORESIGHT_FUZZ_READER.
constexpr int kImageSet = 0;     // ReadImageSet over the whole directory
constexpr int kCalibration = 1;  // ReadCalibrationCsv of the file alone
constexpr int kTerrain = 2;      // ReadTerrainGrid of the file alone
constexpr int kOpenCv = 3;       // ReadOpenCvCamera of the file alone

class Scratch {
 public:
  // A private copy of the good base set, so each input changes exactly one file of an
  // otherwise valid set and the reader gets past the files it reads first.
  Scratch() {
    std::string pattern = (fs::temp_directory_path() / "boresight-fuzz-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) {
      std::perror("mkdtemp");
      abort();
    }
    dir_ = pattern + "/set";
    fs::copy(std::string(BORESIGHT_SOURCE_DIR) + "/tests/data/good", dir_,
             fs::copy_options::recursive);
    root_ = pattern;
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }
  const std::string& dir() const { return dir_; }

 private:
  std::string root_, dir_;
};

[[noreturn]] void Fail(const char* what, const std::string& error) {
  std::fprintf(stderr, "CONTRACT VIOLATION (%s): [%s]\n", what, error.c_str());
  abort();  // libFuzzer records the input as a crash
}

void CheckError(const std::string& error, const std::string& dir) {
  if (error.empty()) Fail("empty error", error);
  for (unsigned char c : error)
    if (c < 0x20 || c == 0x7F) Fail("control byte or second line in the error", error);
  if (error.rfind(dir + "/", 0) != 0) Fail("error does not start with the path", error);
  if (error.find("expected") == std::string::npos) Fail("error says nothing expected", error);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const Scratch* scratch = new Scratch();  // leaked on purpose: no exit-time order
  static const bool cleanup = [] {
    return std::atexit([] { delete scratch; }) == 0;
  }();
  (void)cleanup;
  const std::string path = scratch->dir() + "/" + BORESIGHT_FUZZ_FILE;
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out) Fail("cannot write the scratch file", path);
  }
  std::string error;
  bool ok = false;
  if constexpr (BORESIGHT_FUZZ_READER == kImageSet) {
    boresight::ImageSet set;
    ok = boresight::io::ReadImageSet(scratch->dir(), &set, &error);
  } else if constexpr (BORESIGHT_FUZZ_READER == kCalibration) {
    std::vector<boresight::io::CameraCalibrationRecord> records;
    ok = boresight::io::ReadCalibrationCsv(path, &records, &error);
  } else if constexpr (BORESIGHT_FUZZ_READER == kTerrain) {
    boresight::TerrainGrid grid;
    ok = boresight::io::ReadTerrainGrid(path, &grid, &error);
  } else if constexpr (BORESIGHT_FUZZ_READER == kOpenCv) {
    boresight::io::OpenCvCamera camera;
    ok = boresight::io::ReadOpenCvCamera(path, &camera, &error);
  }
  if (!ok) CheckError(error, scratch->dir());
  return 0;
}
