// Reads the whole (small) file, checks it is one line of text, and hands it to PROJ.
#include "io/crs_io.h"

#include <fstream>
#include <utility>

namespace boresight::io {
namespace {

// A WKT of a compound system is a few kB; more is not a reference system.
constexpr size_t kMaxBytes = 64 * 1024;

}  // namespace

bool ReadCrsFile(const std::string& path, std::string* definition,
                 std::unique_ptr<CrsTransform>* crs, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = path + ": expected a readable file, found none";
    return false;
  }
  std::string text(kMaxBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<size_t>(in.gcount()));
  if (text.size() > kMaxBytes) {
    *error = path + ":1: expected one line of at most " + std::to_string(kMaxBytes) +
             " bytes naming a reference system, found a larger file";
    return false;
  }
  if (text.size() >= 1 && text.back() == '\n') text.pop_back();
  if (text.size() >= 1 && text.back() == '\r') text.pop_back();
  for (size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      *error = path +
               ":2: expected one line naming a reference system, found a second "
               "line";
      return false;
    }
    if (c < 0x20 || c == 0x7f) {
      *error = path +
               ":1: expected text naming a reference system, found control "
               "character " +
               std::to_string(c) + " at byte " + std::to_string(i + 1);
      return false;
    }
  }
  if (text.find_first_not_of(' ') == std::string::npos) {
    *error = path +
             ":1: expected a reference system (an EPSG code such as "
             "EPSG:32636+5773, a PROJ string or WKT), found " +
             (text.empty() ? "an empty file" : "a blank line");
    return false;
  }
  std::string why;
  std::unique_ptr<CrsTransform> t = CrsTransform::Create(text, "", &why);
  if (!t) {
    *error = path + ":1: " + why;
    return false;
  }
  *definition = text;
  *crs = std::move(t);
  return true;
}

}  // namespace boresight::io
