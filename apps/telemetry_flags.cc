// --max_gap_s (see telemetry_flags.h).
#include "apps/telemetry_flags.h"

#include <cmath>

#include "io/image_set_io.h"

DEFINE_double(max_gap_s, 0.0,
              "telemetry sets: the longest sample interval of attitude.csv or "
              "ephemeris.csv an exposure may fall in, s (0 = 5 median intervals of that "
              "stream); an exposure in a longer gap is refused, never extrapolated");

namespace boresight::app {

bool TelemetryFlagsValid(std::string* why) {
  // A day is far beyond any usable gap; the bound keeps a typo from reading as "none".
  if (!std::isfinite(FLAGS_max_gap_s) || FLAGS_max_gap_s < 0.0 || FLAGS_max_gap_s > 86400.0) {
    *why = "--max_gap_s: expected 0 (5 median intervals) or a gap in (0, 86400] s, found " +
           std::to_string(FLAGS_max_gap_s);
    return false;
  }
  return true;
}

bool ReadDatasetWithFlags(const std::string& dir, ImageSet* set, std::string* error) {
  if (!io::ReadImageSet(dir, set, error)) return false;
  if (set->telemetry) set->telemetry->max_gap_s = FLAGS_max_gap_s;
  return true;
}

}  // namespace boresight::app
