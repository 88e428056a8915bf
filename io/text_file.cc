// stdio rather than iostreams: fclose reports the errors of buffered writes.
#include "io/text_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace boresight::io {

bool WriteTextFile(const std::string& path, const std::string& content, std::string* error) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) {
    *error = path + ": expected a writable file, found " + std::strerror(errno);
    return false;
  }
  const size_t written = std::fwrite(content.data(), 1, content.size(), file);
  const int write_errno = errno;
  const bool write_ok = written == content.size();
  const bool close_ok = std::fclose(file) == 0;
  if (!write_ok || !close_ok) {
    *error = path + ": expected a writable file, found " +
             std::strerror(write_ok ? errno : write_errno) + " while writing";
    return false;
  }
  return true;
}

}  // namespace boresight::io
