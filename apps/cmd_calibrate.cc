// `boresight calibrate --dataset=DIR --solver=ceres|iterated|linear|fuzzy|all --out=DIR`:
// estimates each camera's boresight angles from the control points of an image set and
// writes calibration.csv, residuals.csv, points.csv, report.md and the per-image
// residual plot residual_vectors_<camera>.{dat,gp} and each solver's angles
// angles_<camera>.{dat,gp} into --out (atomic);
// for each camera with interior orientation also distortion_<camera>.{dat,gp} and
// residuals_<camera>.{dat,gp}, with their PNGs when gnuplot is on PATH.
// Exit 0 ok, 1 bad data / unobservable / failed solve, 2 bad usage.
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <set>
#include <sstream>

#include "apps/calibration_flags.h"
#include "apps/command.h"
#include "apps/common_flags.h"
#include "apps/convergence_flags.h"
#include "apps/covariance_flags.h"
#include "apps/finite_results.h"
#include "apps/telemetry_flags.h"
#include "ba/calib/calibrate.h"
#include "ba/calib/sigma0_scaling.h"
#include "io/calibration_io.h"
#include "io/calibration_plot.h"
#include "io/calibration_report.h"
#include "io/csv_writer.h"
#include "io/fit_warnings.h"
#include "io/gnuplot_runner.h"
#include "io/image_set_io.h"
#include "io/interior_plot.h"
#include "io/output_dir.h"
#include "io/residual_vector_plot.h"
#include "io/text_file.h"
#include "io/theta_model_io.h"
#include "io/theta_model_plot.h"

namespace boresight::app {
namespace {

constexpr char kName[] = "calibrate";

std::string TraceCsv(const ImageSet& set, const CalibrationRun& run) {
  io::CsvWriter out("trace.csv", {"solver", "camera_id", "pass", "t1_arcsec", "t2_arcsec",
                                  "t3_arcsec"});
  for (const CalibrationResult& r : run.results)
    for (const PassTrace& t : r.trace) {
      out.Text(r.solver);
      out.Id(set.cameras[t.camera].id);
      out.Integer(t.pass);
      for (int i = 0; i < 3; ++i) out.Number(t.theta_rad[i] * kRadToArcsec);
      out.EndRow();
    }
  return out.content();
}

// Markers' adjusted positions (ceres) or catalogue, with their image counts.
std::vector<io::PointEstimate> PointEstimates(const CalibrationData& data,
                                              const CalibrationResult& primary) {
  const ImageSet& set = *data.set;
  std::vector<io::PointEstimate> out(set.points.size());
  std::vector<std::set<int>> images(set.points.size());
  for (const Observation& o : set.observations) images[o.point].insert(o.image);
  for (size_t k = 0; k < set.points.size(); ++k) {
    out[k].n_images = static_cast<int>(images[k].size());
    if (k < primary.points_m.size() && primary.points_m[k]) {
      out[k].position_m = primary.points_m[k];
      out[k].covariance_m2 = primary.point_covariances_m2[k];
    }
  }
  return out;
}

// With --trace every pass keeps a row of theta in memory until trace.csv is written:
// per camera and pass, and for the fuzzy observer's image order per image and pass. A
// run whose rows could exceed this (about 100 MB held, as much written) is refused
// before it starts; the passes' own limits (apps/flag_ranges.cc) are far larger.
constexpr double kMaxTraceRows = 1e6;

// "" or the usage error of a trace that could be too long for `set`.
std::string TraceTooLong(const CalibrateOptions& o, const ImageSet& set) {
  if (!FLAGS_trace) return "";
  const double images = static_cast<double>(set.images.size());
  const double cameras = static_cast<double>(set.cameras.size());
  double rows = 0.0;
  std::string terms;
  auto add = [&](const std::string& flag, int passes, double per_pass,
                 const std::string& what) {
    rows += passes * per_pass;
    terms += (terms.empty() ? "" : " + ") + ("--" + flag + "=" + std::to_string(passes)) +
             " x " + std::to_string(static_cast<long long>(per_pass)) + " " + what;
  };
  for (SolverKind kind : o.solvers) {
    if (kind == SolverKind::kFuzzy) {
      const bool by_image = o.fuzzy.loop_order == FuzzyLoopOrder::kImage;
      add("fuzzy_passes", o.fuzzy.passes, by_image ? images : cameras,
          by_image ? "images" : "cameras");
    } else if (kind == SolverKind::kIterated) {
      add("iterations", o.iterated.iterations, cameras, "cameras");
    } else if (kind == SolverKind::kCeres) {
      add("max_iterations", o.ceres.solver.max_iterations + 1, cameras, "cameras");
    }
  }
  if (rows <= kMaxTraceRows) return "";
  char found[32];
  std::snprintf(found, sizeof(found), "%.0f", rows);
  return "--trace: expected at most 1000000 trace rows (each pass keeps one in memory), "
         "found up to " + std::string(found) + " (" + terms +
         "): lower the passes or drop --trace";
}

// A time-varying theta: the headline's angles are theta0 (at the first exposure); the
// further terms follow, one line each.
void PrintThetaTerms(const ImageSet& set, const ThetaModel& model,
                     const CameraCalibration& cal) {
  const std::vector<std::string> names = model.TermNames();
  for (size_t j = 0; j < names.size() && j < cal.theta_terms_rad.size(); ++j) {
    std::cout << "  " << set.cameras[cal.camera].id << " " << names[j] << ":";
    for (int i = 0; i < 3; ++i) {
      if (cal.held[i]) {
        std::cout << " t" << i + 1 << " held";
        continue;
      }
      char buf[64];
      std::snprintf(buf, sizeof(buf), " t%d %+.4f\"", i + 1,
                    cal.theta_terms_rad[j][i] * kRadToArcsec);
      std::cout << buf;
      if (cal.theta_model_covariance_rad2) {
        const int k = static_cast<int>(3 * (j + 1)) + i;
        std::snprintf(buf, sizeof(buf), " ± %.4f\"",
                      std::sqrt(std::max(0.0, (*cal.theta_model_covariance_rad2)(k, k))) *
                          kRadToArcsec);
        std::cout << buf;
      }
    }
    std::cout << (names[j] == "rate_per_day" ? " per day\n" : "\n");
  }
}

int RunCalibrate() {
  if (FLAGS_dataset.empty()) return UsageError(kName, "missing --dataset=DIR");
  if (FLAGS_out.empty()) return UsageError(kName, "missing --out=DIR");
  std::error_code ec;
  if (std::filesystem::exists(FLAGS_out, ec))
    return UsageError(kName, "--out: expected a directory that does not exist yet, found " +
                                 FLAGS_out);
  CalibrateOptions options;
  std::string why;
  if (!CalibrateOptionsFromFlags(&options, &why)) return UsageError(kName, why);

  ImageSet set;
  std::string error;
  if (!ReadDatasetWithFlags(FLAGS_dataset, &set, &error)) {
    std::cerr << error << "\n";
    return kExitBadData;
  }
  CalibrationData data;
  if (!BuildCalibrationData(set, &data, &error)) {
    std::cerr << FLAGS_dataset << "/" << error << "\n";
    return kExitBadData;
  }
  if (const std::string why = TraceTooLong(options, set); !why.empty())
    return UsageError(kName, why);
  CalibrationRun run;
  if (!RunCalibration(data, options, &run, &error)) {
    std::cerr << "boresight calibrate: " << error << "\n";
    return kExitBadData;
  }
  for (const CalibrationResult& r : run.results) {
    LOG(INFO) << r.solver << ": " << r.iterations << " iterations, "
              << r.seconds * 1e3 << " ms, " << r.termination;
    if (!r.converged && !FLAGS_allow_unconverged) {
      std::cerr << "boresight calibrate: " << r.solver << " did not converge ("
                << r.termination << "); rerun with --allow_unconverged to write it anyway\n";
      return kExitBadData;
    }
  }
  // A diverged solve is named by its quantity before anything is written.
  for (const CalibrationResult& r : run.results)
    if (const std::string bad = NonFiniteCalibration(set, r); !bad.empty()) {
      std::cerr << "boresight calibrate: " << bad << "\n";
      return kExitBadData;
    }
  // Before anything is written, so that every output shows the same (scaled) figures;
  // only a solver with a covariance (ceres) has one to scale.
  if (FLAGS_scale_covariance_by_sigma0)
    for (CalibrationResult& r : run.results) {
      std::string why;
      const bool has_covariance = std::any_of(
          r.cameras.begin(), r.cameras.end(),
          [](const CameraCalibration& c) { return c.covariance_rad2.has_value(); });
      if (has_covariance && !ScaleCovarianceBySigma0(&r, &why))
        r.warnings.push_back("--scale_covariance_by_sigma0 not applied: " + why);
    }
  // Every finding also on stderr: a user who does not open report.md must see it.
  // The fit failures first, as WARNING lines with what to try (io/fit_warnings.h).
  for (const std::string& w : io::CalibrationWarnings(run))
    std::cerr << io::StderrWarningLine("calibrate", w) << "\n";
  const CalibrationResult& primary = run.results.front();
  const ThetaModel& model = options.ceres.theta_model;
  io::OutputDir dir;
  // The plots before report.md, which says whether their PNGs were drawn; a set of
  // pinhole cameras has none, and its directory is as it was without them.
  const std::vector<io::InteriorPlots> plots = io::InteriorPlotsOf(data, run);
  io::InteriorPlotOutput plot_files;
  std::vector<std::string> theta_files, theta_lines, vector_files;
  std::string vector_line, angles_line;
  if (!dir.Open(FLAGS_out, &error) ||
      !io::WriteThetaModelPlots(dir.path(), data, options, run, io::GnuplotAvailable(),
                                &theta_files, &theta_lines, &error) ||
      !io::WriteCalibrationCsv(set, run, dir.path() + "/calibration.csv", &error) ||
      !io::WriteResidualsCsv(set, primary, dir.path() + "/residuals.csv", &error) ||
      !io::WritePointsCsv(set, PointEstimates(data, primary), dir.path() + "/points.csv",
                          &error) ||
      !io::WriteInteriorPlots(dir.path(), plots, static_cast<int>(set.cameras.size()),
                              !plots.empty() && io::GnuplotAvailable(), &plot_files,
                              &error) ||
      !io::WriteResidualVectorPlots(
          dir.path(), set, io::ResidualVectorPlotsOf(set, primary),
          io::GnuplotAvailable(), &vector_files, &vector_line, &error) ||
      !io::WriteAnglesPlots(dir.path(), set, run, io::GnuplotAvailable(), &vector_files,
                            &angles_line, &error) ||
      !io::WriteTextFile(dir.path() + "/report.md",
                         io::CalibrationReportMarkdown(
                             FLAGS_dataset, data, options, run, plot_files.report_lines,
                             theta_lines, vector_line, angles_line),
                         &error) ||
      (FLAGS_trace &&
       !io::WriteTextFile(dir.path() + "/trace.csv", TraceCsv(set, run), &error)) ||
      (!model.IsConstant() &&
       !io::WriteThetaModelFiles(set, data.phases, primary, dir.path(), &error)) ||
      !dir.Commit(&error)) {
    std::cerr << "boresight calibrate: " << error << "\n";
    return kExitBadData;
  }
  // The headline for the terminal: each solver's angles; the details are in report.md.
  for (const CalibrationResult& r : run.results)
    for (const CameraCalibration& cal : r.cameras) {
      std::cout << set.cameras[cal.camera].id << " " << r.solver << ":";
      for (int i = 0; i < 3; ++i) {
        std::cout << " t" << i + 1 << " ";
        if (cal.held[i]) {
          std::cout << "held";
          continue;
        }
        char buf[64];
        std::snprintf(buf, sizeof(buf), "%+.3f\"", cal.theta_rad[i] * kRadToArcsec);
        std::cout << buf;
        if (cal.covariance_rad2) {
          std::snprintf(buf, sizeof(buf), " ± %.3f\"",
                        std::sqrt((*cal.covariance_rad2)(i, i)) * kRadToArcsec);
          std::cout << buf;
        }
      }
      if (cal.clock_estimated) {
        char buf[96];
        std::snprintf(buf, sizeof(buf), " clock %+.6f ms", cal.time_offset_s * 1e3);
        std::cout << buf;
        if (cal.sd_time_offset_s) {
          std::snprintf(buf, sizeof(buf), " ± %.6f ms", *cal.sd_time_offset_s * 1e3);
          std::cout << buf;
        }
      }
      std::cout << "\n";
      PrintThetaTerms(set, model, cal);
    }
  std::cout << "wrote " << FLAGS_out
            << "/{calibration.csv,residuals.csv,points.csv,report.md"
            << (model.IsConstant()
                    ? ""
                    : ",theta_model.csv,theta_model_covariance.csv,theta_per_image.csv")
            << "}\n";
  for (const std::string& f : theta_files) plot_files.files.push_back(f);
  for (const std::string& f : vector_files) plot_files.files.push_back(f);
  if (!plot_files.files.empty()) {
    std::cout << "wrote " << FLAGS_out << "/{";
    for (size_t k = 0; k < plot_files.files.size(); ++k)
      std::cout << (k > 0 ? "," : "") << plot_files.files[k];
    std::cout << "}\n";
  }
  return kExitOk;
}

const Registrar kRegistrar({
    .name = kName,
    .summary = "estimate the boresight angles of each camera from control points",
    .usage = "boresight calibrate --dataset=DIR --solver=ceres|iterated|linear|fuzzy|all "
             "--out=DIR",
    .flag_files = {"apps/cmd_calibrate.cc", "apps/telemetry_flags.cc",
                   "apps/calibration_flags.cc", "apps/robust_flags.cc",
                   "apps/interior_flags.cc", "apps/convergence_flags.cc",
                   "apps/covariance_flags.cc"},
    .common_flags = {"dataset", "out"},
    .run = RunCalibrate,
});

}  // namespace
}  // namespace boresight::app
