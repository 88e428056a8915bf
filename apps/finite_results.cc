// The finite checks of solver results (see finite_results.h). Each figure is named as
// the output files name it (theta t1, sd_focal_m, the covariance), so the message says
// which quantity diverged without pointing into a file that is never written.
#include "apps/finite_results.h"

#include <cmath>
#include <optional>
#include <string>
#include <utility>

namespace boresight::app {
namespace {

// Keeps the first figure that is not finite, with the name of what holds it.
class FirstNonFinite {
 public:
  explicit FirstNonFinite(std::string owner) : owner_(std::move(owner)) {}

  void Check(const std::string& what, double value) {
    if (!message_.empty() || std::isfinite(value)) return;
    message_ = owner_ + ": expected a finite " + what + ", found " +
               (std::isnan(value) ? "nan"
                : value > 0       ? "inf"
                                  : "-inf") +
               " (the solve diverged: no output written)";
  }
  void Check(const std::string& what, const std::optional<double>& value) {
    if (value) Check(what, *value);
  }
  template <typename Matrix>
  void CheckAll(const std::string& what, const Matrix& m) {
    for (int i = 0; i < m.rows(); ++i)
      for (int j = 0; j < m.cols(); ++j) Check(what, m(i, j));
  }
  template <typename Matrix>
  void CheckAll(const std::string& what, const std::optional<Matrix>& m) {
    if (m) CheckAll(what, *m);
  }
  const std::string& message() const { return message_; }

 private:
  std::string owner_;
  std::string message_;
};

std::string Quoted(const std::string& id) { return "'" + id + "'"; }

}  // namespace

std::string NonFiniteCalibration(const ImageSet& set, const CalibrationResult& result) {
  for (const CameraCalibration& c : result.cameras) {
    const std::string id =
        c.camera >= 0 && c.camera < static_cast<int>(set.cameras.size())
            ? set.cameras[c.camera].id
            : std::to_string(c.camera);
    FirstNonFinite check(result.solver + ": camera " + Quoted(id));
    for (int i = 0; i < 3; ++i)
      check.Check("theta t" + std::to_string(i + 1), c.theta_rad[i]);
    check.CheckAll("theta covariance", c.covariance_rad2);
    check.Check("focal_m", c.focal_m);
    check.Check("sd_focal_m", c.sd_focal_m);
    if (c.interior) check.CheckAll("interior orientation", InteriorValues(*c.interior));
    check.CheckAll("interior covariance", c.interior_covariance);
    check.Check("time_offset_s", c.time_offset_s);
    check.Check("sd_time_offset_s", c.sd_time_offset_s);
    if (!check.message().empty()) return check.message();
  }
  FirstNonFinite check(result.solver);
  check.Check("final cost", result.final_cost);
  check.Check("sigma0", result.sigma0);
  for (const PassTrace& t : result.trace)
    check.CheckAll("theta in pass " + std::to_string(t.pass) + " of the trace",
                   t.theta_rad);
  if (!check.message().empty()) return check.message();
  for (size_t k = 0; k < result.points_m.size(); ++k) {
    FirstNonFinite point(
        result.solver + ": point " +
        Quoted(k < set.points.size() ? set.points[k].id : std::to_string(k)));
    point.CheckAll("position", result.points_m[k]);
    if (k < result.point_covariances_m2.size())
      point.CheckAll("position covariance", result.point_covariances_m2[k]);
    if (!point.message().empty()) return point.message();
  }
  return NonFiniteResiduals(set, result.residuals);
}

std::string NonFinitePoints(const ImageSet& set,
                            const std::vector<LocatedPoint>& points) {
  for (const LocatedPoint& p : points) {
    if (!p.located) continue;  // written without a position
    FirstNonFinite check(
        "point " + Quoted(p.point >= 0 && p.point < static_cast<int>(set.points.size())
                              ? set.points[p.point].id
                              : std::to_string(p.point)));
    check.CheckAll("position", p.position_m);
    check.Check("latitude", p.geodetic.lat_rad);
    check.Check("longitude", p.geodetic.lon_rad);
    check.Check("height", p.geodetic.h_m);
    check.CheckAll("position covariance", p.covariance_m2);
    if (p.accuracy) {
      check.CheckAll("ENU sd", p.accuracy->sd_enu_m);
      check.Check("CE90", p.accuracy->ce90_m);
      check.Check("LE90", p.accuracy->le90_m);
    }
    check.Check("height used", p.height_used_m);
    check.Check("height sd", p.height_sigma_m);
    if (p.check_error_enu_m) check.CheckAll("check-point error", *p.check_error_enu_m);
    if (!check.message().empty()) return check.message();
  }
  return "";
}

std::string NonFiniteResiduals(const ImageSet& set,
                               const std::vector<ObservationResidual>& residuals) {
  for (const ObservationResidual& r : residuals) {
    const bool known =
        r.observation >= 0 && r.observation < static_cast<int>(set.observations.size());
    FirstNonFinite check(known ? "observation of point " +
                                     Quoted(set.observations[r.observation].point_id) +
                                     " in image " +
                                     Quoted(set.observations[r.observation].image_id)
                               : "observation " + std::to_string(r.observation));
    check.Check("residual res_col_px", r.res_col_px);
    check.Check("residual res_row_px", r.res_row_px);
    check.Check("residual norm_res", r.norm_res);
    if (!check.message().empty()) return check.message();
  }
  return "";
}

}  // namespace boresight::app
