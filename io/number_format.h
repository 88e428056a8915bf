// Numbers as the writer prints them: the shortest decimal that reads back to the same
// double (std::to_chars), so files stay readable and read(write(x)) == x exactly.
#ifndef BORESIGHT_IO_NUMBER_FORMAT_H_
#define BORESIGHT_IO_NUMBER_FORMAT_H_

#include <string>

namespace boresight::io {

// Shortest round-trip decimal of a finite `value` ("0.1", "6378137", "1e-05").
std::string FormatNumber(double value);

// One number by a printf format ("%.3f", "%+.3g"), for what people read (reports, plot
// titles); files keep FormatNumber's exact numbers.
std::string FormatWith(const char* format, double value);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_NUMBER_FORMAT_H_
