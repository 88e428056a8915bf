// An image's RPC from its calibrated camera (see image_rpc.h).
#include "ba/georef/image_rpc.h"

#include <algorithm>
#include <cmath>

#include "ba/geometry/wgs84.h"

namespace boresight {

bool ImageRpcOptions::IsValid(std::string* why) const {
  if (grid_cols < 4 || grid_rows < 4 || grid_heights < 4) {
    *why = "the RPC fit grid needs at least 4 columns, rows and heights";
    return false;
  }
  return true;
}

std::vector<Eigen::Vector2d> ImageHeightRanges(const ImageSet& set,
                                               const std::vector<LocatedPoint>* located,
                                               double margin_m) {
  std::vector<const LocatedPoint*> of_point(set.points.size(), nullptr);
  if (located != nullptr)
    for (const LocatedPoint& p : *located)
      if (p.located && p.point >= 0) of_point[p.point] = &p;
  std::vector<Eigen::Vector2d> range(set.images.size(),
                                     Eigen::Vector2d(INFINITY, -INFINITY));
  for (const Observation& o : set.observations) {
    const Point& point = set.points[o.point];
    double h;
    if (of_point[o.point] != nullptr)
      h = of_point[o.point]->geodetic.h_m;
    else if (point.has_position)
      h = point.h_m;
    else
      continue;
    range[o.image] = {std::min(range[o.image][0], h), std::max(range[o.image][1], h)};
  }
  for (Eigen::Vector2d& r : range) {
    if (!(r[0] <= r[1])) r.setZero();
    r += Eigen::Vector2d(-margin_m, margin_m);
  }
  return range;
}

bool RpcGridSamples(const GeorefContext& context, int image, double h_min_m,
                    double h_max_m, int n_cols, int n_rows, int n_heights, double offset,
                    std::vector<RpcSample>* samples, std::string* error) {
  const ImageSet& set = *context.set;
  const Camera& camera = set.cameras[set.images[image].camera];
  // Fit grid: n nodes from edge to edge; check grid (offset 0.5): the n - 1 cell centres.
  auto axis = [offset](int n, double from, double to) {
    std::vector<double> v;
    const double step = (to - from) / (n - 1);
    for (int i = 0; i + (offset > 0.0 ? 1 : 0) < n; ++i)
      v.push_back(from + (i + offset) * step);
    return v;
  };
  const std::vector<double> cols = axis(n_cols, -0.5, camera.cols - 0.5);
  const std::vector<double> rows = axis(n_rows, -0.5, camera.rows - 0.5);
  const std::vector<double> heights = axis(n_heights, h_min_m, h_max_m);
  samples->clear();
  samples->reserve(cols.size() * rows.size() * heights.size());
  for (double row : rows)
    for (double col : cols) {
      LineOfSight line;
      if (!MakePixelLineOfSight(set, context.exposures, context.calibration, image, col,
                                row, &line, error))
        return false;
      for (double h : heights) {
        Eigen::Vector3d point;
        if (!IntersectSurface(line, h, &point, error)) {
          *error = "image '" + set.images[image].id + "': pixel (" + std::to_string(col) +
                   ", " + std::to_string(row) + "): " + *error;
          return false;
        }
        const Geodetic g = GeodeticFromEcef(point);
        samples->push_back(RpcSample{g.lat_rad, g.lon_rad, h, col, row});
      }
    }
  return true;
}

bool FitImageRpc(const GeorefContext& context, int image, double h_min_m, double h_max_m,
                 const ImageRpcOptions& options, ImageRpc* rpc, std::string* error) {
  if (!options.IsValid(error)) return false;
  if (!(h_max_m > h_min_m)) {
    *error = "an RPC fit needs a height range, found [" + std::to_string(h_min_m) + ", " +
             std::to_string(h_max_m) + "] m";
    return false;
  }
  const Camera& camera = context.set->cameras[context.set->images[image].camera];
  std::vector<RpcSample> fit, check;
  if (!RpcGridSamples(context, image, h_min_m, h_max_m, options.grid_cols,
                      options.grid_rows, options.grid_heights, 0.0, &fit, error) ||
      !RpcGridSamples(context, image, h_min_m, h_max_m, options.grid_cols,
                      options.grid_rows, options.grid_heights, 0.5, &check, error))
    return false;
  ImageRpc out;
  out.image = image;
  out.h_min_m = h_min_m;
  out.h_max_m = h_max_m;
  if (!FitRpc(fit, camera.cols, camera.rows, &out.model, error)) {
    *error = "image '" + context.set->images[image].id + "': " + *error;
    return false;
  }
  out.fit = RpcErrorOn(out.model, fit);
  out.check = RpcErrorOn(out.model, check);
  *rpc = out;
  return true;
}

}  // namespace boresight
