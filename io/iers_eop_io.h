// IERS Earth orientation files as eop.csv rows: the Rapid Service's finals2000A
// (finals2000A.all, .data, .daily: Bulletin A values flagged I, IERS, or P, prediction)
// and the EOP 14 C04 series (final values). Both fixed width, read by columns (1-based,
// as their format statements give them); UT1-UTC in s, polar motion in arcsec.
#ifndef BORESIGHT_IO_IERS_EOP_IO_H_
#define BORESIGHT_IO_IERS_EOP_IO_H_

#include <string>
#include <vector>

#include "ba/geometry/earth_orientation.h"

namespace boresight::io {

// One day of either file: the eop.csv row and where its values come from.
struct IersEopDay {
  EopRow eop;                  // date written from the MJD (YYYY-MM-DD)
  char polar_motion_flag = 0;  // 'I' or 'P' (column 17); 0 for C04
  char ut1_utc_flag = 0;       // 'I' or 'P' (column 58); 0 for C04
  int line = 0;                // physical line of the file
};

struct IersEopSeries {
  std::vector<IersEopDay> days;  // MJDs strictly increasing
  // finals2000A: dated lines without values after the last day with them (the end of
  // finals2000A.all, past its predictions); skipped. One between days is an error.
  int trailing_days_without_values = 0;
  int header_lines = 0;  // C04: the text lines before the first dated one (skipped)
};

// Reads the finals2000A file `path` (readme.finals2000A): YYMMDD in columns 1-6, the MJD
// (0h UTC) in 8-15, polar motion x in 19-27 and y in 38-46 with their flag in 17,
// UT1-UTC in 59-68 with its flag in 58; errors, LOD, dX/dY and Bulletin B are not read.
// Errors are "path:line: columns a-b (what): expected ..., found ..." for a short line,
// a field that is not a number, a flag other than I or P, a date that is not the MJD's,
// an MJD that is not a whole day or not after the line before, or a value beyond
// eop.csv's physical range (io/eop_io.h).
bool ReadIersFinals2000A(const std::string& path, IersEopSeries* series,
                         std::string* error);

// Reads the EOP 14 C04 file `path`, FORMAT(3(I4),I7,2(F11.6),2(F12.7),...): the date in
// columns 1-12, the MJD in 13-19, x and y in 20-30 and 31-41, UT1-UTC in 42-53. Its
// header (every line before the first that starts with a four-digit year) is skipped,
// then every non-blank line must be a day. Errors as ReadIersFinals2000A's.
bool ReadIersC04(const std::string& path, IersEopSeries* series, std::string* error);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_IERS_EOP_IO_H_
