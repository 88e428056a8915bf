// eop.csv: daily Earth orientation parameters (date YYYY-MM-DD, ut1_utc_s, xp_arcsec,
// yp_arcsec), dates strictly increasing; the MJD of each date comes from ERFA eraCal2jd.
#ifndef BORESIGHT_IO_EOP_IO_H_
#define BORESIGHT_IO_EOP_IO_H_

#include <string>

#include "ba/geometry/earth_orientation.h"

namespace boresight::io {

// Reads eop.csv at `path` (the caller decides whether it exists).
bool ReadEopCsv(const std::string& path, EopTable* table, std::string* error);

// Writes eop.csv for `table` to `path`.
bool WriteEopCsv(const EopTable& table, const std::string& path, std::string* error);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_EOP_IO_H_
