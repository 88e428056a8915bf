// Markdown for people: numbers rounded for reading (objects.csv keeps full precision).
#include "io/georef_report.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "ba/geometry/wgs84.h"
#include "ba/model/id_lookup.h"
#include "io/fit_warnings.h"
#include "io/number_format.h"

namespace boresight::io {
namespace {

std::string F(const char* fmt, double v) { return FormatWith(fmt, v); }

}  // namespace

std::string LocatedPointsTable(const ImageSet& set,
                               const std::vector<LocatedPoint>& points) {
  std::ostringstream md;
  md << "| point | role | method | images | lat (deg) | lon (deg) | h (m) | sd E/N/U (m) "
        "| "
        "CE90 (m) | LE90 (m) | convergence (deg) | height used (m) |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const LocatedPoint& p : points) {
    const Point& point = set.points[p.point];
    md << "| " << point.id << " | " << PointRoleName(point.role) << " | "
       << (p.located ? p.method + " (" + p.solver + ")" : "not located: " + p.note)
       << " | " << p.n_images << " | ";
    if (!p.located) {
      md << "| | | | | | | |\n";
      continue;
    }
    md << F("%.7f", p.geodetic.lat_rad * kRadToDeg) << " | "
       << F("%.7f", p.geodetic.lon_rad * kRadToDeg) << " | " << F("%.2f", p.geodetic.h_m)
       << " | ";
    if (p.accuracy)
      md << F("%.2f", p.accuracy->sd_enu_m.x()) << " / "
         << F("%.2f", p.accuracy->sd_enu_m.y()) << " / "
         << F("%.2f", p.accuracy->sd_enu_m.z()) << " | " << F("%.2f", p.accuracy->ce90_m)
         << " | " << F("%.2f", p.accuracy->le90_m) << " | ";
    else
      md << "no covariance | | | ";
    md << (p.n_images >= 2 ? F("%.2f", p.convergence_rad * kRadToDeg) +
                                 (p.near_parallel ? " (near-parallel)" : "")
                           : std::string("-"))
       << " | "
       << (p.height_used_m
               ? F("%.2f", *p.height_used_m) + " ± " + F("%.2f", *p.height_sigma_m)
               : std::string("-"))
       << " |\n";
  }
  return md.str();
}

std::string CheckPointsSection(const ImageSet& set,
                               const std::vector<LocatedPoint>& points,
                               const CheckPointStats& stats) {
  std::ostringstream md;
  md << "\n## Check points\n\nCheck points never enter an adjustment: each is located on "
        "its own, like an object, and compared with its catalogue position (estimate "
        "minus "
        "catalogue, in the catalogue's east/north/up frame).\n\n";
  if (stats.n == 0) {
    md << "No located check points.\n";
    return md.str();
  }
  md << "| point | err E (m) | err N (m) | err U (m) |\n|---|---|---|---|\n";
  for (const LocatedPoint& p : points)
    if (p.check_error_enu_m)
      md << "| " << set.points[p.point].id << " | "
         << F("%+.3f", p.check_error_enu_m->x()) << " | "
         << F("%+.3f", p.check_error_enu_m->y()) << " | "
         << F("%+.3f", p.check_error_enu_m->z()) << " |\n";
  md << "\nOver " << stats.n << " check point(s): RMSE E/N/U "
     << F("%.3f", stats.rmse_enu_m.x()) << " / " << F("%.3f", stats.rmse_enu_m.y())
     << " / " << F("%.3f", stats.rmse_enu_m.z()) << " m (horizontal "
     << F("%.3f", stats.rmse_horizontal_m) << " m); empirical CE90 "
     << F("%.3f", stats.ce90_m) << " m, LE90 " << F("%.3f", stats.le90_m)
     << " m (90th percentiles of the horizontal and vertical errors"
     << (stats.n < 10 ? "; with fewer than 10 points these are rough" : "") << ").\n";
  if (stats.nees_n > 0)
    md << "Each error against its covariance (the estimate's and the catalogue's "
          "sigma_e/n/u_m): mean NEES "
       << F("%.2f", stats.mean_nees) << " over " << stats.nees_n
       << " point(s), 3 if the sds are right (the points share theta's error, so the "
          "mean scatters more than for independent points).\n";
  return md.str();
}

std::string TruthSection(const ImageSet& set, const std::vector<LocatedPoint>& points) {
  if (!set.truth) return "";
  double worst = 0.0, sum = 0.0;
  int n = 0;
  // (A repeated truth id is refused when truth/points.csv is read.)
  const IdLookup truth_of(set.truth->points, &Truth::PointTruth::point_id);
  for (const LocatedPoint& p : points) {
    if (!p.located || set.points[p.point].role == PointRole::kControl) continue;
    const int i = truth_of(set.points[p.point].id);
    if (i < 0) continue;
    const Truth::PointTruth& t = set.truth->points[i];
    const Eigen::Vector3d x =
        EcefFromGeodetic(Geodetic{t.lat_deg * kDegToRad, t.lon_deg * kDegToRad, t.h_m});
    const double e = (p.position_m - x).norm();
    worst = std::max(worst, e);
    sum += e * e;
    ++n;
  }
  if (n == 0) return "";
  return "\n## Against the simulator's truth (truth/; not used by the solve)\n\n3-D "
         "error over " +
         std::to_string(n) + " located object/check point(s): RMS " +
         F("%.3f", std::sqrt(sum / n)) + " m, largest " + F("%.3f", worst) + " m.\n";
}

std::string GeorefReportMarkdown(const std::string& dataset,
                                 const std::string& calibration, const ImageSet& set,
                                 const GeorefOptions& options,
                                 const GeorefResult& result) {
  std::ostringstream md;
  md << "# boresight georef\n\n- dataset: `" << dataset << "`\n- calibration: `"
     << calibration << "`\n- method: " << GeorefMethodName(options.method)
     << " (multi: least-squares intersection of the lines of sight, eq. 2, refined by "
        "Ceres "
        "with collinearity residuals; single: one line of sight with a height source)\n"
     << "- single-image solver: " << SingleSolverName(options.single_solver);
  if (options.single_solver == SingleSolver::kFuzzy)
    md << " (the paper's eqs. 4-5 with the fuzzy observer, a reconstruction; N_L = "
       << options.fuzzy.passes << ", eq. 4 sign "
       << (options.fuzzy.printed_sign ? "as printed (a - s)" : "derived (s - a)") << ")";
  md << "\n- height source: " << HeightSourceName(options.height.kind);
  if (!options.height.label.empty()) md << " (`" << options.height.label << "`)";
  md << ", height sd " << F("%g", options.height.sigma_m) << " m"
     << (options.height.kind == HeightSourceKind::kPoints
             ? " where points.csv gives no sigma_u_m"
             : "")
     << "\n- near-parallel threshold: "
     << F("%g", options.min_convergence_rad * kRadToDeg) << " deg\n"
     << "- boresight angles: held at the calibration; their covariance "
     << (result.theta_propagated ? "WAS propagated (theta a block with the calibration's "
                                   "Gaussian prior, marginalised)"
                                 : "was NOT propagated (the calibration gives none, or "
                                   "propagation is off): sds exclude the calibration's "
                                   "uncertainty")
     << "\n- focal length: the calibration's; its sd "
     << (result.focal_propagated ? "propagated" : "not propagated (none given)") << "\n"
     << "- per-image star-tracker and GPS errors: "
     << (options.locate.estimate_attitudes && options.locate.estimate_positions
             ? "estimated with their priors, so the sds include them"
             : "partly held at the measured values")
     << "\n- each point is located in its own problem (points do not share the per-image "
        "corrections; `boresight adjust` solves everything jointly)\n\n## Points\n\n"
     << LocatedPointsTable(set, result.points)
     << CheckPointsSection(set, result.points, result.checks)
     << TruthSection(set, result.points);
  md << "\n## Warnings\n\n";
  if (result.warnings.empty()) md << "None.\n";
  for (const std::string& w : FitFailuresFirst(result.warnings)) md << "- " << w << "\n";
  return md.str();
}

}  // namespace boresight::io
