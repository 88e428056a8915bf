// The calibrated camera of one image as an RPC00B model (rpc_fit.h): sensor pixels on a
// grid over the whole frame (edges included) located at several heights by the tool's
// own line of sight (MakePixelLineOfSight, IntersectSurface), fitted by least squares;
// the fit's error is measured on an independent check grid (the centres of the fit
// grid's cells, at heights midway between its levels), never on the fitted points.
#ifndef BORESIGHT_BA_GEOREF_IMAGE_RPC_H_
#define BORESIGHT_BA_GEOREF_IMAGE_RPC_H_

#include <string>
#include <vector>

#include "ba/georef/georef.h"
#include "ba/georef/rpc_fit.h"

namespace boresight {

struct ImageRpcOptions {
  int grid_cols = 15;    // fit grid: pixel columns across the frame (>= 4)
  int grid_rows = 15;    // pixel rows (>= 4)
  int grid_heights = 7;  // height levels (>= 4: the cubic in H needs them)
  bool IsValid(std::string* why) const;
};

struct ImageRpc {
  int image = -1;
  double h_min_m = 0.0, h_max_m = 0.0;  // the height range fitted (ellipsoidal)
  RpcModel model;
  RpcFitError fit;    // on the fit grid
  RpcFitError check;  // on the check grid: the figure to report
};

// Per image, the ellipsoidal height range (min, max) of the points it observes, widened
// by margin_m on both sides: a point's located height where `located` has it (georef,
// adjust), else its catalogue h_m; 0 for an image none of whose points has a height.
std::vector<Eigen::Vector2d> ImageHeightRanges(const ImageSet& set,
                                               const std::vector<LocatedPoint>* located,
                                               double margin_m);

// The grid samples of image `image` between the two heights: n_cols x n_rows pixels from
// edge to edge (offset = 0) or the cell centres (offset = 0.5, one fewer per axis), at
// n_heights levels (offset 0.5: midway between them). False with *error naming the
// image when a pixel has no line of sight or a line misses a height's surface.
bool RpcGridSamples(const GeorefContext& context, int image, double h_min_m,
                    double h_max_m, int n_cols, int n_rows, int n_heights, double offset,
                    std::vector<RpcSample>* samples, std::string* error);

// Fits image `image`'s RPC over [h_min_m, h_max_m] (h_max_m > h_min_m) and measures it.
bool FitImageRpc(const GeorefContext& context, int image, double h_min_m, double h_max_m,
                 const ImageRpcOptions& options, ImageRpc* rpc, std::string* error);

}  // namespace boresight

#endif  // BORESIGHT_BA_GEOREF_IMAGE_RPC_H_
