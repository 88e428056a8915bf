// Small pieces shared by the gnuplot files the tool writes (io/ellipse_plot.h,
// io/interior_plot.h): free-form names (an experiment row, a camera id) as parts of file
// names, and the 1-2-5 magnification of arrows and ellipses drawn over a larger scale.
#ifndef BORESIGHT_IO_PLOT_UTIL_H_
#define BORESIGHT_IO_PLOT_UTIL_H_

#include <string>

namespace boresight::io {

// `name` as a file-name part, one to one: letters, digits and '-' as they are, any other
// byte (the separator '_' too) as _XX in hex, so that two names never share a file and
// none leaves its directory: "a/b" -> "a_2Fb", "CAM_1" -> "CAM_5F1".
std::string FileNamePart(const std::string& name);

// The largest 1-2-5 number (..., 0.5, 1, 2, 5, 10, ...) not above x; x > 0 and finite.
double Nice125Below(double x);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_PLOT_UTIL_H_
