// Markdown of the interior orientation (see interior_report.h): numbers rounded for
// reading; calibration.csv keeps them whole.
#include "io/interior_report.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "ba/calib/interior_selection.h"
#include "io/number_format.h"

namespace boresight::io {
namespace {

std::string F(const char* fmt, double v) { return FormatWith(fmt, v); }

// The camera in the run's first result that estimates the interior (ceres in
// calibrate, adjust in adjust; the reference solvers hold it).
const CameraCalibration* CeresCamera(const CalibrationRun& run, int camera) {
  for (const CalibrationResult& r : run.results)
    if (r.solver == "ceres" || r.solver == "adjust")
      for (const CameraCalibration& c : r.cameras)
        if (c.camera == camera) return &c;
  return nullptr;
}

void ParameterTable(const ImageSet& set, int c, const CalibrationRun& run,
                    std::ostringstream& md) {
  const Camera& camera = set.cameras[c];
  const CameraCalibration* cal = CeresCamera(run, c);
  const Truth::CameraTruth* truth = nullptr;
  if (set.truth)
    for (const Truth::CameraTruth& t : set.truth->cameras)
      if (t.camera_id == camera.id && t.has_interior) truth = &t;
  const Eigen::Matrix<double, 7, 1> model = InteriorValues(InteriorOf(camera));
  const Eigen::Matrix<double, 7, 1> sigma = camera.InteriorSigmas();
  md << "| " << camera.id << " | camera.csv | prior sd | estimate | sd |"
     << (truth ? " estimate - truth |" : "") << "\n|---|---|---|---|---|"
     << (truth ? "---|" : "") << "\n";
  for (int j = 0; j < 7; ++j) {
    const char* fmt = j < 2 ? "%.4f" : "%.6g";
    md << "| " << InteriorParameterName(j) << (j < 2 ? " (px)" : "") << " | "
       << F(fmt, model[j]) << " | " << (sigma[j] > 0.0 ? F("%.3g", sigma[j]) : "known")
       << " | ";
    if (cal == nullptr) {
      md << "not estimated (no ceres solve) | |";
    } else {
      const double v = InteriorValues(cal->interior.value_or(InteriorOf(camera)))[j];
      md << F(fmt, v) << " | ";
      if (!cal->interior_estimated[j]) md << "held |";
      else if (cal->interior_covariance)
        md << F("%.3g", std::sqrt(std::max(0.0, (*cal->interior_covariance)(j, j)))) << " |";
      else md << "no covariance |";
      if (truth) {
        const InteriorOrientation t{truth->cx_px, truth->cy_px, truth->distortion};
        md << " " << F("%+.3g", v - InteriorValues(t)[j]) << " |";
      }
    }
    md << "\n";
  }
  md << "\n";
}

void CorrelationTable(const CameraCorrelation& c, std::ostringstream& md) {
  md << "Correlations of the estimated parameters (the data with the priors, nuisance "
        "known, before solving; |rho| above the threshold is named below):\n\n|";
  for (const std::string& n : c.names) md << " | " << n;
  md << " |\n|---|";
  for (size_t k = 0; k < c.names.size(); ++k) md << "---|";
  md << "\n";
  for (size_t a = 0; a < c.names.size(); ++a) {
    md << "| " << c.names[a];
    for (size_t b = 0; b < c.names.size(); ++b)
      md << " | " << (b < a ? std::string() : F("%+.3f", c.correlation(a, b)));
    md << " |\n";
  }
  md << "\n";
  for (const std::string& f : c.findings) md << "- " << f << "\n";
  if (!c.findings.empty()) md << "\n";
}

}  // namespace

std::string InteriorReportMarkdown(const ImageSet& set, const CalibrationRun& run,
                                   const std::vector<std::string>& plot_lines) {
  std::ostringstream md;
  bool any = false;
  for (size_t c = 0; c < set.cameras.size(); ++c) {
    if (!set.cameras[c].HasInterior()) continue;
    if (!any)
      md << "\n## Interior orientation\n\nPrincipal point (px) and Brown-Conrady "
            "coefficients (OpenCV convention, on normalised coordinates); a parameter is "
            "estimated where camera.csv gives its prior sd and --estimate_interior selects "
            "it, else held at camera.csv's value.\n\n";
    any = true;
    ParameterTable(set, static_cast<int>(c), run, md);
    if (c < plot_lines.size() && !plot_lines[c].empty()) md << plot_lines[c] << "\n\n";
    for (const CameraCorrelation& cc : run.interior_correlations)
      if (cc.camera == static_cast<int>(c) && cc.refusal.empty()) CorrelationTable(cc, md);
  }
  return md.str();
}

}  // namespace boresight::io
