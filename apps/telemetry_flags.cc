// --max_gap_s (see telemetry_flags.h).
#include "apps/telemetry_flags.h"

#include "io/image_set_io.h"

DEFINE_double(max_gap_s, 0.0,
              "telemetry sets: the longest sample interval of attitude.csv or "
              "ephemeris.csv an exposure may fall in, s (0 = 5 median intervals of that "
              "stream); an exposure in a longer gap is refused, never extrapolated");

namespace boresight::app {

bool ReadDatasetWithFlags(const std::string& dir, ImageSet* set, std::string* error) {
  if (!io::ReadImageSet(dir, set, error)) return false;
  if (set->telemetry) set->telemetry->max_gap_s = FLAGS_max_gap_s;
  return true;
}

}  // namespace boresight::app
