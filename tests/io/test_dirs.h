// Test helpers over tests/data: the good base set, overlays of replaced files on it
// (tests/data/bad/<case>/, tests/data/good_inertial/), and scratch directories that
// are removed when the test ends.
#ifndef BORESIGHT_TESTS_IO_TEST_DIRS_H_
#define BORESIGHT_TESTS_IO_TEST_DIRS_H_

#include <string>

namespace boresight::io::testing {

std::string DataDir();  // <source>/tests/data

// A fresh empty directory under the test temp dir, removed by the destructor.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name);
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// Copies tests/data/good (or the set named in `overlay_dir`/base.txt, e.g.
// good_telemetry) into `dest`, then the files of `overlay_dir` over it (all but
// expected_error.txt, remove.txt and base.txt), then deletes the paths listed in
// remove.txt.
void MakeOverlaySet(const std::string& overlay_dir, const std::string& dest);

std::string ReadWholeFile(const std::string& path);
void WriteWholeFile(const std::string& path, const std::string& content);

}  // namespace boresight::io::testing

#endif  // BORESIGHT_TESTS_IO_TEST_DIRS_H_
