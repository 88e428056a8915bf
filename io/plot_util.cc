// File-name parts and 1-2-5 numbers of the plots (see plot_util.h).
#include "io/plot_util.h"

#include <cctype>
#include <cmath>
#include <cstdio>

namespace boresight::io {

std::string FileNamePart(const std::string& name) {
  std::string out;
  for (char c : name) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '-') {
      out += c;
    } else {
      char hex[4];
      std::snprintf(hex, sizeof(hex), "_%02X", u);
      out += hex;
    }
  }
  return out;
}

double Nice125Below(double x) {
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * p <= x) return m * p;
  return p;
}

}  // namespace boresight::io
