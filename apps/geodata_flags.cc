// --output_crs and --rpc_height_margin_m (see geodata_flags.h); the margin's range is in
// apps/flag_ranges.cc.
#include "apps/geodata_flags.h"

DEFINE_string(
    output_crs, "wgs84",
    "system of objects.gpkg's geometry: wgs84 (EPSG:4326, lon/lat deg) | "
    "dataset (the set's crs.txt system, e.g. UTM + EGM96; transformed by PROJ)");
DEFINE_double(rpc_height_margin_m, 500.0,
              "each image's RPC (rpc/<image_id>_RPC.TXT) is fitted over the height range "
              "of its points +- this, m (1 to 10000)");

namespace boresight::app {

bool OutputCrsFlagValid(std::string* why) {
  if (FLAGS_output_crs == "wgs84" || FLAGS_output_crs == "dataset") return true;
  *why = "--output_crs: expected wgs84|dataset, found '" + FLAGS_output_crs + "'";
  return false;
}

bool OutputCrsOf(const ImageSet& set, const std::string& dataset, std::string* crs,
                 std::string* why) {
  crs->clear();
  if (FLAGS_output_crs != "dataset") return true;
  if (set.crs.empty()) {
    *why = "--output_crs=dataset: expected a set with crs.txt, found none in " + dataset;
    return false;
  }
  *crs = set.crs;
  return true;
}

}  // namespace boresight::app
