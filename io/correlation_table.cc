// Upper triangle only: the matrix is symmetric, and half the numbers read faster.
#include "io/correlation_table.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "ba/model/units.h"
#include "io/number_format.h"

namespace boresight::io {
namespace {

// The factor from the covariance's unit to the report's, and the unit's name.
double ReportScale(const std::string& name, std::string* unit) {
  if (name.size() == 2 && name[0] == 't') {
    *unit = "arcsec";
    return kRadToArcsec;
  }
  if (name == "df") {
    *unit = "ppm";
    return 1e6;
  }
  if (name == "cx" || name == "cy") {
    *unit = "px";
    return 1.0;
  }
  if (name == "dt") {
    *unit = "ms";
    return 1e3;
  }
  *unit = "";
  return 1.0;
}

}  // namespace

Eigen::MatrixXd CorrelationOf(const Eigen::MatrixXd& c) {
  const Eigen::Index n = c.rows();
  Eigen::MatrixXd rho = Eigen::MatrixXd::Identity(n, n);
  for (Eigen::Index a = 0; a < n; ++a)
    for (Eigen::Index b = 0; b < n; ++b)
      if (a != b && c(a, a) > 0.0 && c(b, b) > 0.0)
        rho(a, b) = c(a, b) / std::sqrt(c(a, a) * c(b, b));
  return rho;
}

std::string ParameterCorrelationMarkdown(const ImageSet& set,
                                         const CalibrationResult& r) {
  std::ostringstream md;
  for (const CameraCalibration& cal : r.cameras) {
    if (!cal.parameter_covariance || cal.parameter_names.empty()) continue;
    const Eigen::MatrixXd& c = *cal.parameter_covariance;
    const Eigen::MatrixXd rho = CorrelationOf(c);
    const size_t n = cal.parameter_names.size();
    md << "\n### Correlations of the estimated parameters, " << set.cameras[cal.camera].id
       << "\n\nAfter the adjustment, every nuisance quantity marginalised "
          "(df: the relative focal-length correction; upper triangle):\n\n| | sd";
    for (const std::string& name : cal.parameter_names) md << " | " << name;
    md << " |\n|---|---|";
    for (size_t k = 0; k < n; ++k) md << "---|";
    md << "\n";
    for (size_t a = 0; a < n; ++a) {
      std::string unit;
      const double scale = ReportScale(cal.parameter_names[a], &unit);
      md << "| " << cal.parameter_names[a] << " | "
         << FormatWith("%.3g", std::sqrt(std::max(0.0, c(a, a))) * scale)
         << (unit.empty() ? "" : " ") << unit;
      for (size_t b = 0; b < n; ++b)
        md << " | " << (b < a ? std::string() : FormatWith("%+.3f", rho(a, b)));
      md << " |\n";
    }
  }
  return md.str();
}

}  // namespace boresight::io
