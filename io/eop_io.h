// eop.csv: daily Earth orientation parameters (date YYYY-MM-DD, ut1_utc_s, xp_arcsec,
// yp_arcsec), dates strictly increasing; the MJD of each date comes from ERFA eraCal2jd.
#ifndef BORESIGHT_IO_EOP_IO_H_
#define BORESIGHT_IO_EOP_IO_H_

#include <string>
#include <utility>
#include <vector>

#include "ba/geometry/earth_orientation.h"

namespace boresight::io {

// The physical range of the parameters (issue 12): |UT1 - UTC| < 0.9 s by the definition
// of UTC, and the pole has never been observed 1 arcsec from its reference. A value
// beyond is a unit mistake (ms for s, mas for arcsec) that would move every line of
// sight, not data.
constexpr double kMaxUt1UtcS = 0.9;
constexpr double kMaxPolarMotionArcsec = 1.0;

// Reads eop.csv at `path` (the caller decides whether it exists).
bool ReadEopCsv(const std::string& path, EopTable* table, std::string* error);

// Writes eop.csv for `table` to `path`.
bool WriteEopCsv(const EopTable& table, const std::string& path, std::string* error);

// An `extra_*` column written after the four (the reader ignores it): a name and one
// text per row of the table.
using EopExtraColumn = std::pair<std::string, std::vector<std::string>>;

// The text WriteEopCsv writes, with `extra` columns appended; `file_label` names the file
// in errors (an extra text the reader could not read back).
bool EopCsvText(const EopTable& table, const std::vector<EopExtraColumn>& extra,
                const std::string& file_label, std::string* text, std::string* error);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_EOP_IO_H_
