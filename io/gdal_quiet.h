// GDAL reports its errors on stderr by default; the tool says what went wrong in its own
// one line (file:line: expected ..., found ...), so GDAL is kept quiet while a reader or
// writer runs and its message (CPLGetLastErrorMsg) is quoted where it helps.
#ifndef BORESIGHT_IO_GDAL_QUIET_H_
#define BORESIGHT_IO_GDAL_QUIET_H_

#include <cpl_error.h>

namespace boresight::io {

// Silences GDAL's stderr messages for its lifetime (and clears the last error).
class QuietGdal {
 public:
  QuietGdal() {
    CPLPushErrorHandler(CPLQuietErrorHandler);
    CPLErrorReset();
  }
  ~QuietGdal() { CPLPopErrorHandler(); }
  QuietGdal(const QuietGdal&) = delete;
  QuietGdal& operator=(const QuietGdal&) = delete;
};

}  // namespace boresight::io

#endif  // BORESIGHT_IO_GDAL_QUIET_H_
