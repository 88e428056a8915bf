// The theta model's report section (see theta_model_report.h).
#include "io/theta_model_report.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "ba/geometry/utc_time.h"
#include "ba/model/units.h"
#include "io/number_format.h"

namespace boresight::io {
namespace {

std::string F(const char* fmt, double v) { return FormatWith(fmt, v); }

// The terms of every camera of `r` with their sds, what the data alone give for each
// (when `observability` has the camera) and the error against truth/theta_model.csv.
std::string ThetaTermsTable(const ImageSet& set, const ThetaModel& model,
                            const CalibrationResult& r,
                            const std::vector<ThetaModelObservability>& observability) {
  std::ostringstream md;
  std::vector<std::string> names = model.TermNames();
  names.insert(names.begin(), "theta0");
  const bool truth = set.truth && !set.truth->theta_terms.empty();
  const bool alone = !observability.empty();
  md << "| camera | term | t1 | t2 | t3 |"
     << (alone ? " sd from the data alone (t1, t2, t3) |" : "")
     << (truth ? " estimate - truth (t1, t2, t3) |" : "") << "\n|---|---|---|---|---|"
     << (alone ? "---|" : "") << (truth ? "---|" : "") << "\n";
  for (const CameraCalibration& cal : r.cameras) {
    const ThetaModelObservability* obs = nullptr;
    for (const ThetaModelObservability& o : observability)
      if (o.camera == cal.camera) obs = &o;
    for (size_t j = 0; j < names.size(); ++j) {
      const Eigen::Vector3d v = j == 0 ? cal.theta_rad : cal.theta_terms_rad.at(j - 1);
      md << "| " << set.cameras[cal.camera].id << " | " << names[j];
      for (int a = 0; a < 3; ++a) {
        const int k = static_cast<int>(3 * j) + a;
        md << " | ";
        if (cal.held[a]) {
          md << "held";
          continue;
        }
        md << F("%+.4f", v[a] * kRadToArcsec);
        if (cal.theta_model_covariance_rad2)
          md << " ± "
             << F("%.4f",
                  std::sqrt(std::max(0.0, (*cal.theta_model_covariance_rad2)(k, k))) *
                      kRadToArcsec);
      }
      md << " |";
      if (alone) {
        md << " ";
        for (int a = 0; a < 3 && obs != nullptr; ++a)
          md << (a > 0 ? ", " : "") << F("%.3g", obs->sd[3 * j + a] * kRadToArcsec);
        md << " |";
      }
      if (truth) {
        md << " ";
        for (const Truth::ThetaTermTruth& t : set.truth->theta_terms)
          if (t.camera_id == set.cameras[cal.camera].id && t.term == names[j])
            for (int a = 0; a < 3; ++a)
              md << (a > 0 ? ", " : "") << F("%+.4f", v[a] * kRadToArcsec - t.arcsec[a]);
        md << " |";
      }
      md << "\n";
    }
  }
  return md.str();
}

}  // namespace

std::string ThetaModelReportMarkdown(const CalibrationData& data,
                                     const CalibrateOptions& options,
                                     const CalibrationRun& run,
                                     const std::vector<std::string>& plot_lines) {
  const ThetaModel& model = options.ceres.theta_model;
  if (model.IsConstant() || run.results.empty()) return "";
  const ImageSet& set = *data.set;
  std::ostringstream md;
  md << "\n## Boresight over time (--theta_model=" << ThetaModelName(model) << ")\n\n";
  size_t first = 0;
  double days = 0.0, u_min = 360.0, u_max = 0.0;
  for (size_t i = 0; i < data.phases.size(); ++i) {
    if (data.phases[i].days < data.phases[first].days) first = i;
    days = std::max(days, data.phases[i].days);
    if (data.phases[i].has_u) {
      u_min = std::min(u_min, data.phases[i].u_rad * kRadToDeg);
      u_max = std::max(u_max, data.phases[i].u_rad * kRadToDeg);
    }
  }
  md << "theta(t) = theta0 + rate (t - t0) + sum_k [a_k cos(k u) + b_k sin(k u)], t0 the "
        "first exposure ("
     << FormatIsoUtc(data.exposures[first].epoch, 6) << ", image '"
     << set.images[first].id << "'), u the argument of latitude. The exposures span "
     << F("%.4f", days) << " days";
  if (u_min <= u_max)
    md << " and u from " << F("%.2f", u_min) << " to " << F("%.2f", u_max) << " deg";
  md << ". calibration.csv holds theta0 (theta at t0); theta_model.csv the terms (with "
        "t0), theta_model_covariance.csv their covariance and theta_per_image.csv theta "
        "at each exposure, with its sd; `georef --theta_model_csv=theta_model.csv` "
        "applies the model. Orbital terms in arcsec, the rate in arcsec per day, ± one "
        "sd.\n\n";
  md << ThetaTermsTable(set, model, run.results.front(), run.theta_observability);
  if (run.theta_model_choice) {
    const ThetaModelChoice& c = *run.theta_model_choice;
    md << "\nModel choice: the nested models solved on the same sightings; each step's "
          "likelihood-ratio statistic (the drop of the chi-square, 2 x final cost) is "
          "chi2(extra parameters) when the smaller model is true.\n\n"
          "| model | chi-square | degrees of freedom | LR against the one before | extra "
          "parameters | p |\n|---|---|---|---|---|---|\n";
    for (size_t k = 0; k < c.fits.size(); ++k) {
      const ThetaModelFit& f = c.fits[k];
      md << "| " << ThetaModelName(f.model) << (f.converged ? "" : " (not converged)")
         << " | " << F("%.6g", f.chi2) << " | " << f.degrees_of_freedom << " | ";
      if (k == 0)
        md << "- | - | - |\n";
      else
        md << F("%.4g", f.lr) << " | " << f.lr_dof << " | " << F("%.3g", f.p_value)
           << " |\n";
    }
    md << "\nThe data support **" << ThetaModelName(c.supported) << "** at level "
       << F("%g", c.alpha) << " (the largest model whose own step has p below it).";
    if (!c.caveat.empty()) md << " " << c.caveat << ".";
    md << "\n";
  }
  if (!plot_lines.empty()) {
    md << "\nPlots (each pass calibrated alone with a constant theta, as points):\n\n";
    for (const std::string& line : plot_lines) md << line << "\n";
  }
  return md.str();
}

std::string AdjustThetaModelSection(const ImageSet& set, const CalibrationResult& r) {
  if (r.theta_model.IsConstant()) return "";
  std::ostringstream md;
  md << "\n## Boresight over time (--theta_model=" << ThetaModelName(r.theta_model)
     << ")\n\ntheta(t) = theta0 + rate (t - t0) + sum_k [a_k cos(k u) + b_k sin(k u)], "
        "t0 the first exposure ("
     << FormatIsoUtc(r.theta_t0, 6)
     << "), u the argument of latitude; the exposures span "
     << F("%.4f", r.theta_span_days)
     << " days. Estimated with the objects and every nuisance parameter; the terms were "
        "first checked on the control points' sightings as calibrate checks them. "
        "theta_model.csv, theta_model_covariance.csv and theta_per_image.csv as "
        "calibrate writes them; calibration.csv holds theta0. Orbital terms in arcsec, "
        "the rate in arcsec per day, ± one sd.\n\n"
     << ThetaTermsTable(set, r.theta_model, r, {}) << "\n";
  return md.str();
}

}  // namespace boresight::io
