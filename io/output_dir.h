// Output directories that appear whole or not at all: files are written into a
// temporary sibling (DIR.tmp-<pid>) that is renamed to DIR by Commit(); destroying an
// uncommitted OutputDir removes the temporary. A DIR that already exists is refused, so
// is a name longer than NAME_MAX (255 bytes); a name too long for ".tmp-<pid>" to be
// added gets a temporary named by its first bytes and a hash of the whole name.
// WriteNewFile gives one output file the same guarantee.
#ifndef BORESIGHT_IO_OUTPUT_DIR_H_
#define BORESIGHT_IO_OUTPUT_DIR_H_

#include <string>

namespace boresight::io {

class OutputDir {
 public:
  OutputDir() = default;
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  // Creates the temporary directory for `final_dir`. Fails (with *error) when
  // final_dir exists or its parent cannot be written. First removes the temporaries
  // final_dir.tmp-<pid> whose process is gone (a SIGKILLed run) and names them in one
  // line on stderr; those of live processes are left alone.
  bool Open(const std::string& final_dir, std::string* error);

  // Whether Open(final_dir) would succeed now, found by opening and removing the
  // temporary: apps/main.cc calls it before a command runs, so that an --out that
  // cannot be created fails at once rather than after a long solve. Errors as Open().
  static bool CheckCreatable(const std::string& final_dir, std::string* error);

  // Where to write now (the temporary directory).
  const std::string& path() const { return temp_dir_; }
  const std::string& final_path() const { return final_dir_; }

  // Renames the temporary directory to the final one; an interrupt (SIGINT, SIGTERM,
  // SIGHUP) sees the rename either not begun or done (io/interrupt_cleanup.h).
  bool Commit(std::string* error);

 private:
  std::string final_dir_;
  std::string temp_dir_;
  bool committed_ = false;
};

// Writes `content` as the new file `path`, whole or not at all: into an OutputDir's
// temporary sibling (so an interrupt removes it), then renamed to `path` without
// replacing anything. Fails with *error when `path` exists, ends in '/', or its parent
// cannot be written.
bool WriteNewFile(const std::string& path, const std::string& content,
                  std::string* error);

// A path inside an OutputDir's temporary (DIR.tmp-<pid>/file) as it is named once
// committed (DIR/file); any other path unchanged. For messages: the temporary is removed
// when the run fails, so naming it would point at nothing the user ever sees.
std::string CommittedName(const std::string& path);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_OUTPUT_DIR_H_
