// Writing a whole text file with every error checked (open, write, close), for the
// image-set writer and the reports: a full disk must not leave a silently short file.
#ifndef BORESIGHT_IO_TEXT_FILE_H_
#define BORESIGHT_IO_TEXT_FILE_H_

#include <string>

namespace boresight::io {

// Creates or truncates `path` and writes `content`. On failure returns false with
// *error = "path: expected a writable file, found <reason>".
bool WriteTextFile(const std::string& path, const std::string& content, std::string* error);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_TEXT_FILE_H_
