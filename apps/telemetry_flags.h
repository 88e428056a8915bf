// --max_gap_s, shared by the commands that read an image set (each lists
// apps/telemetry_flags.cc among its flag files): the longest telemetry sample interval
// an exposure may fall in (FLIGHT-DATA.md "Telemetry streams"). ReadDatasetWithFlags
// reads the set and gives it the flag's value (its range is apps/flag_ranges.cc's).
#ifndef BORESIGHT_APPS_TELEMETRY_FLAGS_H_
#define BORESIGHT_APPS_TELEMETRY_FLAGS_H_

#include <string>

#include <gflags/gflags.h>

#include "ba/model/image_set.h"

DECLARE_double(max_gap_s);

namespace boresight::app {

// io::ReadImageSet, then --max_gap_s onto the set's telemetry (when it has streams).
bool ReadDatasetWithFlags(const std::string& dir, ImageSet* set, std::string* error);

}  // namespace boresight::app

#endif  // BORESIGHT_APPS_TELEMETRY_FLAGS_H_
