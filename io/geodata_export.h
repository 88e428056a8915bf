// The outputs for the next tools (FLIGHT-DATA.md) as one step of georef, adjust and
// rpc: every image's RPC00B fit (ba/georef/image_rpc.h) written to DIR/rpc/ with its
// fit error for report.md (and a warning above kRpcWarnPx), and objects.gpkg with the
// images' footprints (ba/georef/ground_shapes.h) located on the run's terrain or the
// ellipsoid. DIR is an OutputDir's temporary: nothing appears unless the run commits.
#ifndef BORESIGHT_IO_GEODATA_EXPORT_H_
#define BORESIGHT_IO_GEODATA_EXPORT_H_

#include <string>
#include <vector>

#include "ba/georef/georef.h"
#include "ba/georef/image_rpc.h"

namespace boresight::io {

// An RPC whose check-grid error exceeds this (px) is named in a warning: beyond it the
// model no longer stands in for the camera at the level of a centroid's error.
constexpr double kRpcWarnPx = 0.01;

struct RpcExport {
  double margin_m = 500.0;  // --rpc_height_margin_m
  std::string poses;        // what the poses are, for the report ("measured", "adjusted")
  std::vector<ImageRpc> images;
  std::vector<std::string> files;  // per image, relative to DIR ("rpc/I01_RPC.TXT")
  std::vector<std::string> warnings;
};

// Fits each image of the context over the height range of its points (located heights
// from `located` when given) +- margin_m and writes DIR/rpc/<stem>_RPC.TXT. An image
// that cannot be fitted (a sensor pixel whose line misses a height's surface: a frame
// reaching over the horizon) is an error when `strict` (boresight rpc, whose only
// output it is), else a warning and no file (georef, adjust: their objects stand).
// The fits run on `threads` threads (1 or 2: two fixed halves of the images, each fit
// its own), the files, warnings and errors in image order whatever the count.
bool WriteRpcDirectory(const GeorefContext& context,
                       const std::vector<LocatedPoint>* located, double margin_m,
                       const std::string& poses, bool strict, int threads,
                       const std::string& dir, RpcExport* rpc, std::string* error);

// report.md's section on them: the model, the pixel convention, a row per image (height
// range, file, fit and check-grid error max / RMS px) and the warnings.
std::string RpcReportSection(const ImageSet& set, const RpcExport& rpc);

// DIR/objects.gpkg (io/objects_gpkg.h): the footprints on `terrain` (null: the
// ellipsoid); an image whose corner the terrain cannot take is left out with a warning
// in *warnings. `target_crs` as WriteObjectsGpkg's.
bool WriteGeodata(const GeorefContext& context, const std::vector<LocatedPoint>& points,
                  const TerrainGrid* terrain, const std::string& target_crs,
                  const std::string& dir, std::vector<std::string>* warnings,
                  std::string* error);

// The line for report.md naming objects.gpkg's layers and system.
std::string GeodataReportSection(const std::vector<LocatedPoint>& points,
                                 const std::string& target_crs,
                                 const std::vector<std::string>& warnings);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_GEODATA_EXPORT_H_
