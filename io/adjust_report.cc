// Markdown for people: numbers rounded for reading (the CSV files keep full precision).
#include "io/adjust_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "ba/calib/residuals_at.h"
#include "ba/calib/sightings.h"
#include "io/correlation_table.h"
#include "io/fit_summary.h"
#include "io/fit_warnings.h"
#include "io/georef_report.h"
#include "io/interior_report.h"
#include "io/number_format.h"
#include "io/residual_tables.h"

namespace boresight::io {
namespace {

std::string F(const char* fmt, double v) { return FormatWith(fmt, v); }

std::string Angles(const CameraCalibration& c) {
  std::string s;
  for (int i = 0; i < 3; ++i) {
    if (i) s += ", ";
    // Appended piecewise: GCC 12 warns (-Wrestrict, a false positive) on "t" + to_string.
    s += 't';
    s += static_cast<char>('1' + i);
    s += ' ';
    if (c.held[i]) {
      s += "held";
      continue;
    }
    s += F("%+.3f\"", c.theta_rad[i] * kRadToArcsec);
    if (c.covariance_rad2)
      s += " ± " + F("%.3f\"",
                     std::sqrt(std::max(0.0, (*c.covariance_rad2)(i, i))) * kRadToArcsec);
  }
  return s;
}

// " in 20 parts of at most 604 columns (4 shared)" for a reduced system the batched step
// held by parts, else "".
std::string StepParts(const AdjustResult& r) {
  if (r.reduced_parts < 2) return "";
  return " in " + std::to_string(r.reduced_parts) + " parts of at most " +
         std::to_string(r.largest_part_columns) + " columns (" +
         std::to_string(r.reduced_shared) + " shared)";
}

}  // namespace

std::string AdjustReportMarkdown(const std::string& dataset, const ImageSet& set,
                                 const AdjustOptions& options, const AdjustResult& r,
                                 const TwoStepComparison* two_step) {
  const CalibrationResult& cal = r.calibration;
  std::ostringstream md;
  md << "# boresight adjust\n\n- dataset: `" << dataset << "`\n"
     << "- one Ceres problem ("
     << (r.schur_structure == "batched"
             ? std::string("boresight's Levenberg-Marquardt with the batched Schur step")
             : "Levenberg-Marquardt, " + r.linear_solver)
     << " on a reduced system of " << r.reduced_columns << " columns" << StepParts(r)
     << ", "
     << (r.schur_structure == "batched"
             ? std::string("formed 64 points at a time")
             : "eliminator " +
                   (r.schur_structure.empty() ? std::string("-") : r.schur_structure))
     << ", points eliminated first by the Schur complement) over: boresight angles per "
        "camera, "
     << (options.estimate_points ? "control points with their catalogue priors, "
                                 : "control points held at the catalogue, ")
     << "object points (free; a height prior from `"
     << HeightSourceName(options.height.kind) << "` with sd "
     << F("%g", options.height.sigma_m) << " m for objects seen once), "
     << (options.estimate_attitudes ? "per-image star-tracker corrections with priors, "
                                    : "")
     << (options.estimate_positions ? "per-image GPS corrections with priors, " : "")
     << (options.estimate_focal ? "the focal length with its prior"
                                : "the focal length held at the model")
     << "\n- check points: never in the problem; located afterwards with the adjusted "
        "calibration and compared with their catalogue\n"
     << "- size: " << r.parameter_blocks << " parameter blocks, " << r.residual_blocks
     << " residual blocks\n- " << cal.iterations << " iterations, final cost "
     << F("%.6g", cal.final_cost) << ", " << cal.termination << "\n"
     << "- robust loss: " << RobustLossName(options.robust);
  if (options.robust != RobustLoss::kNone)
    md << " (scale " << F("%g", options.robust_scale_px) << " px)";
  md << "; outlier rejection: ";
  if (options.reject_sigma > 0.0)
    md << "|residual| / sigma_px > " << F("%g", options.reject_sigma) << ", "
       << cal.rejected_observations << " observations rejected (solves: " << r.reject_rounds
       << "; residuals.csv: outlier = 1)\n";
  else
    md << "off\n";
  md << Sigma0Line(cal) << CovarianceScaleLine(cal);
  md << "\n## Boresight angles (arcsec)\n\n";
  for (const CameraCalibration& c : cal.cameras)
    md << "- " << set.cameras[c.camera].id << ": " << Angles(c) << "; focal "
       << F("%.6f", c.focal_m) << " m\n";
  md << ParameterCorrelationMarkdown(set, cal);
  CalibrationRun run;  // the interior section reads the adjustment as a calibration run
  run.results.push_back(cal);
  md << InteriorReportMarkdown(set, run);
  // Before: the control points at the model; the objects' starting positions are not
  // kept by the adjustment, so they have residuals after only.
  CalibrationData data;
  std::string no_data;
  const bool have_before = BuildCalibrationData(set, &data, &no_data);
  const std::vector<ObservationResidual> before =
      have_before ? ResidualsAtModel(data, {}) : std::vector<ObservationResidual>{};
  md << "\n## Residuals (px, predicted - measured)\n\nAfter: at the adjustment, every "
        "observation used (control and object points); before: the control points at the "
        "model (theta 0, camera.csv's focal length, measured poses, catalogue markers), "
        "which is all the adjustment's start has without its intersections. Observations "
        "and RMS over the used ones; rejected ones are counted apart.\n\n"
        "### Per image\n\n"
     << ResidualTableMarkdown(set, cal.residuals, have_before ? &before : nullptr,
                              ResidualGrouping::kImage)
     << "\n### Per point\n\n"
     << ResidualTableMarkdown(set, cal.residuals, have_before ? &before : nullptr,
                              ResidualGrouping::kPoint);
  md << "\n## Points\n\n"
     << LocatedPointsTable(set, r.points) << CheckPointsSection(set, r.points, r.checks)
     << TruthSection(set, r.points);

  md << "\n## Compared with calibrate-then-georef on the same set\n\n";
  if (two_step == nullptr || !two_step->done) {
    md << "Not available: "
       << (two_step == nullptr ? std::string("not run (--nocompare)") : two_step->error)
       << "\n";
  } else {
    const CalibrationResult& two = two_step->calibration.results.front();
    md << "Two steps: `calibrate` (Ceres, control points only, unobservable angles held) "
          "then "
          "`georef` (auto) with that calibration and its covariance.\n\n";
    for (const CameraCalibration& c : two.cameras)
      md << "- " << set.cameras[c.camera].id << " two-step: " << Angles(c) << "\n";
    md << "\n| point | joint - two-step (m) | sd joint E/N/U (m) | sd two-step E/N/U (m) "
          "|\n"
          "|---|---|---|---|\n";
    for (const LocatedPoint& j : r.points) {
      if (!j.located || set.points[j.point].role != PointRole::kObject) continue;
      for (const LocatedPoint& t : two_step->georef.points) {
        if (t.point != j.point || !t.located) continue;
        md << "| " << set.points[j.point].id << " | "
           << F("%.3f", (j.position_m - t.position_m).norm()) << " | ";
        auto sd = [&](const LocatedPoint& p) {
          return p.accuracy ? F("%.2f", p.accuracy->sd_enu_m.x()) + " / " +
                                  F("%.2f", p.accuracy->sd_enu_m.y()) + " / " +
                                  F("%.2f", p.accuracy->sd_enu_m.z())
                            : std::string("-");
        };
        md << sd(j) << " | " << sd(t) << " |\n";
      }
    }
    if (cal.covariance_scaled_by_sigma0)
      md << "\nThe two-step sds are not scaled by sigma0^2: they are the covariance of "
            "the stated sigmas.\n";
    md << "\nThe two-step object sds treat the per-image corrections of each point "
          "independently; the joint sds account for the corrections shared by all "
          "points.\n";
    // The same section for the two-step result, its title saying so (the joint one is
    // above, under Points).
    std::string two_truth = TruthSection(set, two_step->georef.points);
    const std::string title = "## Against the simulator's truth";
    if (const size_t at = two_truth.find(title); at != std::string::npos)
      two_truth.insert(at + title.size(), ", two-step result");
    md << two_truth;
  }
  md << "\n## Warnings\n\n";
  const std::vector<std::string> warnings = AdjustWarnings(r);
  if (warnings.empty()) md << "None.\n";
  for (const std::string& w : warnings) md << "- " << w << "\n";
  return md.str();
}

std::vector<std::string> AdjustWarnings(const AdjustResult& result) {
  std::vector<std::string> warnings = result.warnings;
  const CalibrationResult& cal = result.calibration;
  const std::string s0 =
      Sigma0Warning(cal.sigma0, cal.degrees_of_freedom, cal.chi2_p_value);
  if (!s0.empty()) warnings.push_back(s0);
  return FitFailuresFirst(warnings);
}

std::string AdjustTimingLine(const AdjustResult& r) {
  const AdjustTimings& t = r.timings;
  std::vector<double> per = t.iteration_seconds;
  std::sort(per.begin(), per.end());
  const double median =
      per.empty() ? 0.0
                  : (per.size() % 2 ? per[per.size() / 2]
                                    : 0.5 * (per[per.size() / 2 - 1] + per[per.size() / 2]));
  std::ostringstream line;
  line << "timing: solve " << F("%.3f", t.solve_seconds) << " s in " << per.size()
       << " iterations (median " << F("%.4f", median)
       << " s per iteration; linear solver " << F("%.3f", t.linear_solver_seconds)
       << " s, Jacobians " << F("%.3f", t.jacobian_seconds) << " s, residuals "
       << F("%.3f", t.residual_seconds) << " s), covariance "
       << F("%.3f", t.covariance_seconds) << " s; " << r.linear_solver << " on "
       << r.reduced_columns << " reduced columns" << StepParts(r) << ", eliminator "
       << (r.schur_structure.empty() ? std::string("-") : r.schur_structure)
       << "; covariance in " << r.covariance_parts << " part"
       << (r.covariance_parts == 1 ? "" : "s") << " (" << r.covariance_shared
       << " shared columns)";
  return line.str();
}

}  // namespace boresight::io
