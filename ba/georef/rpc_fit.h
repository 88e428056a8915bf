// A rational polynomial camera, RPC00B (the NITF / GDAL model): normalised line and
// sample as ratios of two cubic polynomials of normalised latitude P, longitude L and
// height H, in the RPC00B term order 1 L P H LP LH PH L^2 P^2 H^2 PLH L^3 LP^2 LH^2 L^2P
// P^3 PH^2 L^2H P^2H H^3. Line and sample are 0-based with integer pixel centres (the
// tool's row_px and col_px; GDAL's raster coordinates are these + 0.5). Angles are
// radians here (io/rpc_io.h writes degrees). The fit is linear least squares.
#ifndef BORESIGHT_BA_GEOREF_RPC_FIT_H_
#define BORESIGHT_BA_GEOREF_RPC_FIT_H_

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace boresight {

using RpcCoefficients = std::array<double, 20>;

struct RpcModel {
  double line_off = 0.0, samp_off = 0.0;      // px
  double line_scale = 1.0, samp_scale = 1.0;  // px (> 0)
  double lat_off_rad = 0.0, lon_off_rad = 0.0, height_off_m = 0.0;
  double lat_scale_rad = 1.0, lon_scale_rad = 1.0, height_scale_m = 1.0;  // > 0
  RpcCoefficients line_num{}, line_den{}, samp_num{}, samp_den{};

  // (col, row) = (sample, line) of the ground point; longitude taken within pi of
  // lon_off_rad.
  Eigen::Vector2d Pixel(double lat_rad, double lon_rad, double h_m) const;
};

// The 20 terms at normalised (P, L, H).
RpcCoefficients RpcTerms(double p, double l, double h);

// A ground point (geodetic, WGS 84) and the pixel that sees it.
struct RpcSample {
  double lat_rad = 0.0, lon_rad = 0.0, h_m = 0.0;
  double col_px = 0.0, row_px = 0.0;
};

// Fits line and sample separately. Offsets and scales normalise the samples' extents
// to [-1, 1] (line and sample over `rows` x `cols` pixels, edges at -0.5 and n - 0.5).
// Each ratio N/D (D's constant term 1) is linearised as N - r D' = r and solved by
// least squares, a rank-revealing QR (column pivoting, on columns scaled to unit norm):
// a mapping close to a polynomial leaves N and D a near-common factor free, and the
// combinations the samples do not determine are set to zero rather than to large
// opposite values; a ridge would instead bias a genuine ratio's coefficients, which
// RpcFitTest.RecoversAnRpcRepresentableMapping recovers to 1e-7. The equations are then
// reweighted by 1/D and solved again (`reweightings` times), so that the residual
// minimised is the pixel error, not D times it. False with *error when there are fewer
// samples than the 39 unknowns or an extent is zero.
bool FitRpc(const std::vector<RpcSample>& samples, int cols, int rows, RpcModel* model,
            std::string* error, int reweightings = 3);

struct RpcFitError {
  int n = 0;
  double max_px = 0.0;  // largest |model pixel - sample pixel|
  double rms_px = 0.0;  // root mean square of that distance
};
RpcFitError RpcErrorOn(const RpcModel& model, const std::vector<RpcSample>& samples);

}  // namespace boresight

#endif  // BORESIGHT_BA_GEOREF_RPC_FIT_H_
