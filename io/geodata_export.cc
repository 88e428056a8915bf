// RPC sidecars and objects.gpkg of a run (see geodata_export.h).
#include "io/geodata_export.h"

#include <filesystem>

#include "ba/estimation/fixed_pieces.h"
#include "ba/georef/ground_shapes.h"
#include "io/number_format.h"
#include "io/objects_gpkg.h"
#include "io/output_dir.h"
#include "io/rpc_io.h"
#include "io/text_file.h"

namespace boresight::io {

bool WriteRpcDirectory(const GeorefContext& context,
                       const std::vector<LocatedPoint>* located, double margin_m,
                       const std::string& poses, bool strict, int threads,
                       const std::string& dir, RpcExport* rpc, std::string* error) {
  const ImageSet& set = *context.set;
  *rpc = RpcExport{};
  rpc->margin_m = margin_m;
  rpc->poses = poses;
  std::error_code ec;
  std::filesystem::create_directory(dir + "/rpc", ec);
  if (ec) {
    *error =
        CommittedName(dir + "/rpc") + ": expected a new directory, found " + ec.message();
    return false;
  }
  const std::vector<Eigen::Vector2d> heights = ImageHeightRanges(set, located, margin_m);
  // The fits first (each reads only the context), in two fixed halves of the images.
  std::vector<ImageRpc> fits(set.images.size());
  std::vector<std::string> whys(set.images.size());
  std::vector<char> fitted(set.images.size(), 0);
  ForEachFixedPiece(threads, [&](int piece) {
    const auto [from, to] = PieceRange(set.images.size(), piece);
    for (size_t i = from; i < to; ++i)
      fitted[i] = FitImageRpc(context, static_cast<int>(i), heights[i][0], heights[i][1],
                              ImageRpcOptions{}, &fits[i], &whys[i]);
  });
  for (size_t i = 0; i < set.images.size(); ++i) {
    const ImageRpc& fit = fits[i];
    const std::string& why = whys[i];
    if (!fitted[i]) {
      if (strict) {
        *error = why;
        return false;
      }
      rpc->warnings.push_back(why + ": no RPC written");
      continue;
    }
    const std::string file = "rpc/" + RpcFileStem(set.images[i].id) + "_RPC.TXT";
    if (!WriteTextFile(dir + "/" + file, RpcText(fit.model), error)) return false;
    if (!(fit.check.max_px <= kRpcWarnPx))
      rpc->warnings.push_back(
          "image '" + set.images[i].id + "': its RPC misses the camera by " +
          FormatWith("%.3g", fit.check.max_px) + " px (max over the check grid; RMS " +
          FormatWith("%.3g", fit.check.rms_px) + " px), above " +
          FormatNumber(kRpcWarnPx) + " px");
    rpc->images.push_back(fit);
    rpc->files.push_back(file);
  }
  return true;
}

std::string RpcReportSection(const ImageSet& set, const RpcExport& rpc) {
  const ImageRpcOptions grid;
  std::string out = "## RPC export\n\n";
  out +=
      "Each image's calibrated camera (boresight, interior orientation, " + rpc.poses +
      " attitude and position) as a GDAL RPC00B model in `rpc/<image_id>_RPC.TXT` (the "
      "sidecar GDAL reads next to `<image_id>.tif`; line and sample 0-based, the first "
      "pixel's centre at 0, so GDAL's pixel/line are these + 0.5; heights above the WGS "
      "84 ellipsoid). Fitted by linear least squares to " +
      std::to_string(grid.grid_cols) + " x " + std::to_string(grid.grid_rows) +
      " pixels (edge to edge) x " + std::to_string(grid.grid_heights) +
      " heights over the height range of the image's points +- " +
      FormatNumber(rpc.margin_m) +
      " m; the error is measured on an independent check grid (the fit grid's cell "
      "centres, heights midway between its levels).\n\n";
  out += "| image | heights (m) | file | fit max / RMS (px) | check max / RMS (px) |\n";
  out += "|---|---|---|---|---|\n";
  for (size_t i = 0; i < rpc.images.size(); ++i) {
    const ImageRpc& r = rpc.images[i];
    out += "| " + set.images[r.image].id + " | " + FormatWith("%.1f", r.h_min_m) +
           " to " + FormatWith("%.1f", r.h_max_m) + " | `" + rpc.files[i] + "` | " +
           FormatWith("%.2e", r.fit.max_px) + " / " + FormatWith("%.2e", r.fit.rms_px) +
           " | " + FormatWith("%.2e", r.check.max_px) + " / " +
           FormatWith("%.2e", r.check.rms_px) + " |\n";
  }
  if (!rpc.warnings.empty()) {
    out += "\nWarnings:\n\n";
    for (const std::string& w : rpc.warnings) out += "- " + w + "\n";
  }
  return out + "\n";
}

bool WriteGeodata(const GeorefContext& context, const std::vector<LocatedPoint>& points,
                  const TerrainGrid* terrain, const std::string& target_crs,
                  const std::string& dir, std::vector<std::string>* warnings,
                  std::string* error) {
  std::vector<FootprintRecord> footprints;
  for (size_t i = 0; i < context.set->images.size(); ++i) {
    FootprintRecord f;
    f.image = static_cast<int>(i);
    f.surface = terrain != nullptr ? "terrain" : "ellipsoid";
    std::string why;
    if (!ImageFootprint(context, f.image, terrain, &f.corners, &why)) {
      warnings->push_back(why + ": no footprint in objects.gpkg");
      continue;
    }
    footprints.push_back(f);
  }
  return WriteObjectsGpkg(dir + "/objects.gpkg", *context.set, points, footprints,
                          target_crs, error);
}

std::string GeodataReportSection(const std::vector<LocatedPoint>& points,
                                 const std::string& target_crs,
                                 const std::vector<std::string>& warnings) {
  std::string out = "## objects.gpkg\n\n";
  out +=
      "Layers `objects` (every located point), `error_ellipses_95` (their horizontal "
      "95 % error ellipses), `" +
      CheckErrorLayerName(CheckErrorScale(points)) +
      "` (check points' errors from the catalogue position, magnified by the factor "
      "in the name) and `footprints` (each image's four sensor corners located on the "
      "height source's terrain, or on the ellipsoid); geometry in " +
      (target_crs.empty() ? std::string("EPSG:4326") : "`" + target_crs + "`") +
      ", the fields lat, lon, h in WGS 84.\n\n";
  for (const std::string& w : warnings) out += "- " + w + "\n";
  if (!warnings.empty()) out += "\n";
  return out;
}

}  // namespace boresight::io
