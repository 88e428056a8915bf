// rpc/<image_id>_RPC.TXT (FLIGHT-DATA.md "Outputs for the next tools"): an image's RPC00B
// model (ba/georef/rpc_fit.h) in the text sidecar GDAL reads next to <image_id>.tif
// (the GeoEye _rpc.txt form of GDALLoadRPCFile: "KEY: value" lines, LINE_OFF ...
// HEIGHT_SCALE, then LINE_NUM_COEFF_1 .. SAMP_DEN_COEFF_20), angles in degrees, heights
// in metres above the WGS 84 ellipsoid, line and sample 0-based with the first pixel's
// centre at 0 (GDAL adds 0.5 for its raster coordinates: OSGeo/gdal#3946).
#ifndef BORESIGHT_IO_RPC_IO_H_
#define BORESIGHT_IO_RPC_IO_H_

#include <string>

#include "ba/georef/rpc_fit.h"

namespace boresight::io {

// The file's text, every number as the shortest decimal that reads back exactly.
std::string RpcText(const RpcModel& model);

// `image_id` as the stem of <stem>_RPC.TXT and <stem>.tif: itself when it holds only
// letters, digits, '.', '_' and '-' and does not start with '.', else every other byte
// (and '%') as %XX, one to one, so no id leaves rpc/ or shares a file.
std::string RpcFileStem(const std::string& image_id);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_RPC_IO_H_
