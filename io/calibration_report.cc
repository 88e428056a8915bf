// Markdown for people: numbers rounded for reading (the CSV files keep full precision).
#include "io/calibration_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "ba/calib/residuals_at.h"
#include "io/correlation_table.h"
#include "io/fit_summary.h"
#include "io/fit_warnings.h"
#include "io/interior_report.h"
#include "io/number_format.h"
#include "io/residual_tables.h"
#include "io/theta_model_report.h"

namespace boresight::io {
namespace {

std::string F(const char* fmt, double v) { return FormatWith(fmt, v); }

std::string OnOff(bool on) { return on ? "estimated with its prior" : "held at the measured value"; }

const char* kAngle[3] = {"t1", "t2", "t3"};

std::string AngleCell(const CameraCalibration& cal, int i) {
  if (cal.held[i]) return "held (unobservable)";
  std::string s = F("%+.3f", cal.theta_rad[i] * kRadToArcsec);
  if (cal.covariance_rad2)
    s += " ± " + F("%.3f", std::sqrt(std::max(0.0, (*cal.covariance_rad2)(i, i))) * kRadToArcsec);
  return s;
}

std::string DescribeSolver(const CalibrationResult& r, const CalibrateOptions& o) {
  if (r.solver == "ceres") {
    const CeresCalibrationOptions& c = o.ceres;
    std::string robust = c.robust == RobustLoss::kNone
                             ? "none"
                             : std::string(c.robust == RobustLoss::kHuber ? "huber" : "cauchy") +
                                   " (scale " + F("%g", c.robust_scale_px) + " px)";
    return std::string("full nonlinear least squares (Ceres, Levenberg-Marquardt), ") +
           (c.model == MeasurementModel::kCollinearity ? "collinearity residuals in pixels"
                                                       : "the paper's direction residual") +
           "; robust loss " + robust;
  }
  if (r.solver == "iterated")
    return "the paper's least squares of equation (1), re-linearised N_L = " +
           std::to_string(o.iterated.iterations) + " times";
  if (r.solver == "linear") return "one least-squares step of equation (1) (the paper's N_L = 1)";
  const FuzzyOptions& f = o.fuzzy;
  return std::string("fuzzy observer (a RECONSTRUCTION of the paper's solver, see "
                     "docs/fuzzy-observer.md): gain ") +
         (f.gain == FuzzyGain::kKalman ? "kalman" : "projection") + ", loop order " +
         (f.loop_order == FuzzyLoopOrder::kImage ? "image" : "sweep") + ", N_L = " +
         std::to_string(f.passes);
}

struct ResidualStats {
  int n = 0;
  double rms_col = 0, rms_row = 0, max_norm = 0;
};

ResidualStats Stats(const CalibrationResult& r) {
  ResidualStats s;
  for (const ObservationResidual& o : r.residuals) {
    if (o.outlier) continue;  // rejected: counted in their own column
    ++s.n;
    s.rms_col += o.res_col_px * o.res_col_px;
    s.rms_row += o.res_row_px * o.res_row_px;
    s.max_norm = std::max(s.max_norm, o.norm_res);
  }
  if (s.n > 0) {
    s.rms_col = std::sqrt(s.rms_col / s.n);
    s.rms_row = std::sqrt(s.rms_row / s.n);
  }
  return s;
}

}  // namespace

std::string CalibrationReportMarkdown(const std::string& dataset,
                                      const CalibrationData& data,
                                      const CalibrateOptions& options,
                                      const CalibrationRun& run,
                                      const std::vector<std::string>& interior_plot_lines,
                                      const std::vector<std::string>& theta_plot_lines,
                                      const std::string& residual_plot_line,
                                      const std::string& angles_plot_line) {
  const ImageSet& set = *data.set;
  std::ostringstream md;
  md << "# Boresight calibration\n\n";
  md << "Image set `" << dataset << "`: " << set.cameras.size() << " camera(s), "
     << set.images.size() << " image(s), " << data.sightings.size()
     << " observations of control points (markers) used; check and object points do not "
        "enter the calibration.\n\n";
  md << "The boresight angles theta = [t1 t2 t3] of a camera are defined by C_EK = "
        "exp(-Phi(theta)) C_EK* (C_EK* the model matrix of camera.csv), about the K/E axes; "
        "t3 is the rotation about the optical axis. Angles in arcsec, ± one standard "
        "deviation.\n\n";
  md << "## Model and assumptions\n\n";
  md << "- Earth orientation: IAU 2006/2000A (ERFA); "
     << (set.eop.empty() ? "**no eop.csv: UT1-UTC and polar motion taken as zero** (real "
                           "data needs them: 0.9 s of UT1-UTC is 13\" of Earth rotation)"
                         : "UT1-UTC and polar motion from eop.csv (" +
                               std::to_string(set.eop.rows().size()) + " rows)")
     << ".\n";
  const CeresCalibrationOptions& c = options.ceres;
  md << "- Nuisance quantities in the Ceres adjustment: marker coordinates "
     << OnOff(c.estimate_points) << "; star-tracker attitude per image "
     << OnOff(c.estimate_attitudes) << "; GPS position per image " << OnOff(c.estimate_positions)
     << "; focal length " << OnOff(c.estimate_focal) << " (only where sigma_focal_rel > 0).\n";
  md << "- Reference solvers (linear, iterated, fuzzy) treat every equation (1) as "
        "independent, with markers, attitudes and positions at their measured values; each "
        "equation is weighted by its expected direction noise.\n\n";

  md << "## Observability\n\n";
  md << "| camera | markers | images | sd t1 | sd t2 | sd t3 (from the data alone, arcsec) | "
        "condition number |\n|---|---|---|---|---|---|---|\n";
  for (const CameraObservability& o : run.observability) {
    md << "| " << set.cameras[o.camera].id << " | " << o.markers << " | " << o.images;
    for (int i = 0; i < 3; ++i)
      md << " | " << (std::isfinite(o.sd_rad[i]) ? F("%.3g", o.sd_rad[i] * kRadToArcsec) : "inf");
    md << " | " << F("%.3g", o.condition) << " |\n";
  }
  md << "\n";
  for (const CameraObservability& o : run.observability)
    for (const std::string& d : o.diagnostics) md << "- **" << d << "**\n";
  for (size_t cam = 0; cam < run.held.size(); ++cam)
    for (int i = 0; i < 3; ++i)
      if (run.held[cam][i])
        md << "- " << set.cameras[cam].id << ": " << kAngle[i]
           << " held at the model value (0) by every solver; no number is reported for it.\n";
  // The clock: what the data tell of dt, and what separates it from the angles and the
  // GPS's along-track error (ba/calib/clock_observability.h).
  for (const CameraClockObservability& o : run.clock_observability)
    md << "- " << (o.unobservable ? "**" + o.diagnostic + "**" : o.summary) << ".\n";
  for (size_t cam = 0; cam < run.held_clock.size(); ++cam)
    if (run.held_clock[cam])
      md << "- " << set.cameras[cam].id << ": clock offset held at camera.csv's "
         << "time_offset_s (" << F("%.6f", set.cameras[cam].time_offset_s * 1e3)
         << " ms) by every solver.\n";
  md << InteriorReportMarkdown(set, run, interior_plot_lines);
  md << "\n## Results\n\n";
  // No wall times here: the files of a run are byte-identical for the same inputs; the
  // command logs times, and boresight_bench measures them properly.
  // The one measure the solvers share: each solution's angles (and focal length) with
  // every nuisance at its measured value (ba/calib/residuals_at.h).
  std::vector<std::string> common(run.results.size(), "-");
  for (size_t k = 0; k < run.results.size(); ++k)
    if (const auto r = ResidualsAtAngles(data, run.results[k].cameras))
      common[k] = F("%.6g", PixelChiSquare(*r));
  md << "| camera | solver | t1 | t2 | t3 | iterations | final cost (own objective) | "
        "pixel chi-square at measured nuisance |\n"
        "|---|---|---|---|---|---|---|---|\n";
  for (size_t cam = 0; cam < set.cameras.size(); ++cam) {
    for (size_t k = 0; k < run.results.size(); ++k) {
      const CalibrationResult& r = run.results[k];
      for (const CameraCalibration& cal : r.cameras) {
        if (cal.camera != static_cast<int>(cam)) continue;
        md << "| " << set.cameras[cam].id << " | " << r.solver;
        for (int i = 0; i < 3; ++i) md << " | " << AngleCell(cal, i);
        md << " | " << r.iterations << " | " << F("%.6g", r.final_cost) << " | "
           << common[k] << " |\n";
      }
    }
  }
  md << "\nThe final costs are not comparable between solvers: each is half the sum of "
        "squares of its own residuals (ceres: the pixel residuals over their sigmas and "
        "every nuisance prior; iterated, linear, fuzzy: equation (1)'s direction "
        "residuals), so a smaller one is not a better fit. The pixel chi-square is one "
        "measure for all: the sum of (|pixel residual| / sigma_px)^2 over the control "
        "sightings at each solution's angles and focal length, poses and markers at "
        "their measured values (all cameras together; \"-\" where a solution also "
        "changes the interior, the clock or theta over time). It is close to what the "
        "reference solvers minimise (equation (1) at the measured nuisance, weighted by "
        "the expected noise of each direction); ceres moves the nuisance as well, so it "
        "is not ceres' objective either: ceres is judged by its sigma0 below, and every "
        "solver against the truth when the set has one.\n";
  if (!angles_plot_line.empty()) md << "\n" << angles_plot_line << "\n";
  md << "\nSolvers:\n";
  for (const CalibrationResult& r : run.results) {
    std::string term = r.termination;
    while (!term.empty() && term.back() == '.') term.pop_back();
    md << "- `" << r.solver << "`: " << DescribeSolver(r, options) << ". " << term << ".\n";
  }
  md << "\nOnly `ceres` reports an uncertainty: it is the marginal covariance of the full "
        "adjustment (all nuisance quantities with their priors). The reference solvers give "
        "point estimates.\n";

  for (const CalibrationResult& r : run.results) {
    if (r.solver != "ceres") continue;
    md << "\n## Ceres adjustment\n\n";
    for (const CameraCalibration& cal : r.cameras) {
      md << "- " << set.cameras[cal.camera].id << ": focal length " << F("%.9g", cal.focal_m)
         << " m";
      if (cal.sd_focal_m) md << " ± " << F("%.3g", *cal.sd_focal_m) << " m";
      md << "\n";
      if (cal.clock_estimated) {
        // The total offset and the correction the images found (ms: the scale of a
        // camera clock's error; at 7 km/s one ms is 7 m on the ground).
        const double model_s = set.cameras[cal.camera].time_offset_s;
        md << "- " << set.cameras[cal.camera].id << ": clock offset time_offset_s "
           << F("%.6f", cal.time_offset_s * 1e3) << " ms";
        if (cal.sd_time_offset_s) md << " ± " << F("%.3g", *cal.sd_time_offset_s * 1e3) << " ms";
        md << " (camera.csv " << F("%.6f", model_s * 1e3) << " ms, prior sd "
           << F("%.3g", set.cameras[cal.camera].sigma_time_offset_s * 1e3)
           << " ms; correction dt " << F("%+.6f", (cal.time_offset_s - model_s) * 1e3)
           << " ms)\n";
      }
    }
    md << Sigma0Line(r) << CovarianceScaleLine(r) << ParameterCorrelationMarkdown(set, r);
  }

  md << ThetaModelReportMarkdown(data, options, run, theta_plot_lines);

  md << "\n## Residuals (pixels, predicted - measured)\n\n| solver | observations | "
        "rejected | RMS col | RMS row | max \\|res\\|/sigma |\n"
        "|---|---|---|---|---|---|\n";
  for (const CalibrationResult& r : run.results) {
    const ResidualStats s = Stats(r);
    md << "| " << r.solver << " | " << s.n << " | " << r.rejected_observations << " | "
       << F("%.4f", s.rms_col) << " | "
       << F("%.4f", s.rms_row) << " | " << F("%.3f", s.max_norm) << " |\n";
  }

  // The first solver's (the one residuals.csv holds) residuals per image and per
  // point; before: at the model, for every solver the same.
  if (!run.results.empty()) {
    const CalibrationResult& first = run.results.front();
    const std::vector<ObservationResidual> before = ResidualsAtModel(data, {});
    md << "\n### Per image, `" << first.solver << "` (px)\n\nAfter: at the solution"
       << (first.solver == "ceres" ? " (nuisance at its estimates)" : "")
       << "; before: at the model (theta 0, camera.csv's focal length, measured poses, "
          "catalogue markers). Observations and RMS over the used ones; "
          "rejected ones are counted apart.\n\n"
       << ResidualTableMarkdown(set, first.residuals, &before, ResidualGrouping::kImage)
       << (residual_plot_line.empty() ? "" : "\n" + residual_plot_line + "\n")
       << "\n### Per point, `" << first.solver << "` (px)\n\n"
       << ResidualTableMarkdown(set, first.residuals, &before, ResidualGrouping::kPoint);
  }

  if (set.truth) {
    md << "\n## Error against the truth (truth/ of a simulated set)\n\n| camera | solver | "
          "t1 | t2 | t3 (estimate - truth, arcsec) |\n|---|---|---|---|---|\n";
    for (const Truth::CameraTruth& t : set.truth->cameras) {
      const int cam = set.CameraIndex(t.camera_id);
      const Eigen::Vector3d truth(t.t1_arcsec, t.t2_arcsec, t.t3_arcsec);
      for (const CalibrationResult& r : run.results)
        for (const CameraCalibration& cal : r.cameras) {
          if (cal.camera != cam) continue;
          md << "| " << t.camera_id << " | " << r.solver;
          for (int i = 0; i < 3; ++i)
            md << " | "
               << (cal.held[i] ? std::string("held")
                               : F("%+.3f", cal.theta_rad[i] * kRadToArcsec - truth[i]));
          md << " |\n";
        }
      md << "\nTrue angles: " << F("%.3f", truth[0]) << "\", " << F("%.3f", truth[1]) << "\", "
         << F("%.3f", truth[2]) << "\".\n";
    }
  }

  std::vector<std::string> warnings = CalibrationWarnings(run);
  // emplace_back, not push_back of a temporary: GCC 12 flags that std::string's move with a
  // false -Warray-bounds (with the precompiled header; io/csv_table.cc, RuleText).
  if (set.eop.empty()) warnings.emplace_back("no eop.csv: UT1-UTC and polar motion taken as zero");
  md << "\n## Warnings\n\n";
  if (warnings.empty()) md << "None.\n";
  for (const std::string& w : warnings) md << "- " << w << "\n";
  return md.str();
}

std::vector<std::string> CalibrationWarnings(const CalibrationRun& run) {
  std::vector<std::string> warnings = run.warnings;
  for (const CalibrationResult& r : run.results) {
    for (const std::string& w : r.warnings) warnings.push_back(r.solver + ": " + w);
    if (!r.converged)
      warnings.push_back(r.solver + ": did not converge (" + r.termination + ")");
    const std::string s0 = Sigma0Warning(r.sigma0, r.degrees_of_freedom, r.chi2_p_value);
    if (!s0.empty()) warnings.push_back(r.solver + ": " + s0);
  }
  return FitFailuresFirst(warnings);
}

}  // namespace boresight::io
