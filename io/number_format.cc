// std::to_chars without a precision is the shortest representation that round-trips
// (C++17 [charconv.to.chars]); it never depends on the locale.
#include "io/number_format.h"

#include <charconv>
#include <cstdio>

namespace boresight::io {

std::string FormatNumber(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

std::string FormatWith(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
}

}  // namespace boresight::io
