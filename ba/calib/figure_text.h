// One number of a diagnostic message in a printf format ("%.3g", "%+.3f"): the
// observability checks word their findings with the figure that shows them.
#ifndef BORESIGHT_BA_CALIB_FIGURE_TEXT_H_
#define BORESIGHT_BA_CALIB_FIGURE_TEXT_H_

#include <cstdio>
#include <string>

namespace boresight {

inline std::string FigureText(const char* format, double value) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), format, value);
  return buf;
}

}  // namespace boresight

#endif  // BORESIGHT_BA_CALIB_FIGURE_TEXT_H_
