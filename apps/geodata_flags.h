// The flags of the outputs for the next tools (FLIGHT-DATA.md): --output_crs, the
// system of objects.gpkg's geometry (georef, adjust), and --rpc_height_margin_m, the
// height range of each image's RPC fit beyond its points (georef, adjust, rpc).
#ifndef BORESIGHT_APPS_GEODATA_FLAGS_H_
#define BORESIGHT_APPS_GEODATA_FLAGS_H_

#include <gflags/gflags.h>

#include <string>

#include "ba/model/image_set.h"

DECLARE_string(output_crs);
DECLARE_double(rpc_height_margin_m);

namespace boresight::app {

// Whether --output_crs holds one of its values; *why names it otherwise (usage).
bool OutputCrsFlagValid(std::string* why);
// The system WriteObjectsGpkg takes for the set: "" (EPSG:4326) or crs.txt's line. False
// with *why (usage) for --output_crs=dataset on a set without crs.txt.
bool OutputCrsOf(const ImageSet& set, const std::string& dataset, std::string* crs,
                 std::string* why);

}  // namespace boresight::app

#endif  // BORESIGHT_APPS_GEODATA_FLAGS_H_
