// RPC00B evaluation and its least-squares fit (see rpc_fit.h): QR of the design matrix
// itself, never the normal equations, whose condition number would be the square of
// its own (a camera's near-polynomial mapping makes it large).
#include "ba/georef/rpc_fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace boresight {
namespace {

double Evaluate(const RpcCoefficients& c, const RpcCoefficients& t) {
  double sum = 0.0;
  for (int i = 0; i < 20; ++i) sum += c[i] * t[i];
  return sum;
}

// Longitude within pi of `centre`: an image across the antimeridian stays contiguous.
double Unwrapped(double lon_rad, double centre_rad) {
  return centre_rad + std::remainder(lon_rad - centre_rad, 2.0 * M_PI);
}

// Normalised (P, L, H) of a sample.
RpcCoefficients TermsOf(const RpcModel& m, double lat_rad, double lon_rad, double h_m) {
  return RpcTerms((lat_rad - m.lat_off_rad) / m.lat_scale_rad,
                  (Unwrapped(lon_rad, m.lon_off_rad) - m.lon_off_rad) / m.lon_scale_rad,
                  (h_m - m.height_off_m) / m.height_scale_m);
}

// One ratio: targets r (normalised), terms per sample -> numerator and denominator.
void FitRatio(const std::vector<RpcCoefficients>& terms, const std::vector<double>& r,
              int reweightings, RpcCoefficients* num, RpcCoefficients* den) {
  const int n = static_cast<int>(terms.size());
  constexpr int kUnknowns = 39;
  std::vector<double> weight(n, 1.0);
  for (int round = 0; round <= reweightings; ++round) {
    Eigen::MatrixXd a(n, kUnknowns);
    Eigen::VectorXd b(n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < 20; ++j) a(i, j) = weight[i] * terms[i][j];
      for (int j = 1; j < 20; ++j) a(i, 19 + j) = -weight[i] * r[i] * terms[i][j];
      b[i] = weight[i] * r[i];
    }
    // Unit columns, so that the rank threshold treats every term alike.
    Eigen::VectorXd scale(kUnknowns);
    for (int j = 0; j < kUnknowns; ++j) {
      const double norm = a.col(j).norm();
      scale[j] = norm > 0.0 ? norm : 1.0;
      a.col(j) /= scale[j];
    }
    const Eigen::VectorXd z = a.colPivHouseholderQr().solve(b).cwiseQuotient(scale);
    for (int j = 0; j < 20; ++j) (*num)[j] = z[j];
    (*den)[0] = 1.0;
    for (int j = 1; j < 20; ++j) (*den)[j] = z[19 + j];
    for (int i = 0; i < n; ++i) {
      const double d = Evaluate(*den, terms[i]);
      weight[i] = std::fabs(d) > 1e-6 ? 1.0 / d : 1e6;
    }
  }
}

}  // namespace

RpcCoefficients RpcTerms(double p, double l, double h) {
  return {1.0,       l,         p,         h,         l * p,     l * h,     p * h,
          l * l,     p * p,     h * h,     p * l * h, l * l * l, l * p * p, l * h * h,
          l * l * p, p * p * p, p * h * h, l * l * h, p * p * h, h * h * h};
}

Eigen::Vector2d RpcModel::Pixel(double lat_rad, double lon_rad, double h_m) const {
  const RpcCoefficients t = TermsOf(*this, lat_rad, lon_rad, h_m);
  return {Evaluate(samp_num, t) / Evaluate(samp_den, t) * samp_scale + samp_off,
          Evaluate(line_num, t) / Evaluate(line_den, t) * line_scale + line_off};
}

bool FitRpc(const std::vector<RpcSample>& samples, int cols, int rows, RpcModel* model,
            std::string* error, int reweightings) {
  if (samples.size() < 39) {
    *error = "an RPC fit needs at least 39 ground points, found " +
             std::to_string(samples.size());
    return false;
  }
  if (cols < 1 || rows < 1) {
    *error = "an RPC fit needs an image of at least one pixel";
    return false;
  }
  RpcModel m;
  m.samp_off = (cols - 1) / 2.0;
  m.line_off = (rows - 1) / 2.0;
  m.samp_scale = cols / 2.0;
  m.line_scale = rows / 2.0;
  // The longitude centre first (a first sample's neighbourhood), then the extents.
  const double lon_ref = samples.front().lon_rad;
  double lat_lo = INFINITY, lat_hi = -INFINITY, lon_lo = INFINITY, lon_hi = -INFINITY;
  double h_lo = INFINITY, h_hi = -INFINITY;
  for (const RpcSample& s : samples) {
    const double lon = Unwrapped(s.lon_rad, lon_ref);
    lat_lo = std::min(lat_lo, s.lat_rad);
    lat_hi = std::max(lat_hi, s.lat_rad);
    lon_lo = std::min(lon_lo, lon);
    lon_hi = std::max(lon_hi, lon);
    h_lo = std::min(h_lo, s.h_m);
    h_hi = std::max(h_hi, s.h_m);
  }
  if (!(lat_hi > lat_lo) || !(lon_hi > lon_lo) || !(h_hi > h_lo)) {
    *error = "an RPC fit needs ground points spread in latitude, longitude and height";
    return false;
  }
  m.lat_off_rad = (lat_lo + lat_hi) / 2.0;
  m.lon_off_rad = std::remainder((lon_lo + lon_hi) / 2.0, 2.0 * M_PI);
  m.height_off_m = (h_lo + h_hi) / 2.0;
  m.lat_scale_rad = (lat_hi - lat_lo) / 2.0;
  m.lon_scale_rad = (lon_hi - lon_lo) / 2.0;
  m.height_scale_m = (h_hi - h_lo) / 2.0;
  std::vector<RpcCoefficients> terms;
  std::vector<double> line(samples.size()), samp(samples.size());
  terms.reserve(samples.size());
  for (size_t i = 0; i < samples.size(); ++i) {
    const RpcSample& s = samples[i];
    terms.push_back(TermsOf(m, s.lat_rad, s.lon_rad, s.h_m));
    line[i] = (s.row_px - m.line_off) / m.line_scale;
    samp[i] = (s.col_px - m.samp_off) / m.samp_scale;
  }
  FitRatio(terms, line, reweightings, &m.line_num, &m.line_den);
  FitRatio(terms, samp, reweightings, &m.samp_num, &m.samp_den);
  *model = m;
  return true;
}

RpcFitError RpcErrorOn(const RpcModel& model, const std::vector<RpcSample>& samples) {
  RpcFitError e;
  double sum2 = 0.0;
  for (const RpcSample& s : samples) {
    const Eigen::Vector2d d =
        model.Pixel(s.lat_rad, s.lon_rad, s.h_m) - Eigen::Vector2d(s.col_px, s.row_px);
    const double dist = std::isfinite(d.norm()) ? d.norm() : INFINITY;
    e.max_px = std::max(e.max_px, dist);
    sum2 += dist * dist;
    ++e.n;
  }
  if (e.n > 0) e.rms_px = std::sqrt(sum2 / e.n);
  return e;
}

}  // namespace boresight
