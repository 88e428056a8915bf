// The applied theta model's section (see applied_theta_model_report.h).
#include "io/applied_theta_model_report.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "ba/calib/theta_coefficients.h"
#include "ba/geometry/utc_time.h"
#include "ba/model/units.h"
#include "io/number_format.h"

namespace boresight::io {
namespace {

// sd of theta at an image: diag(B Sigma B^T), B = [I, basis_1 I, ...].
Eigen::Vector3d SdAt(const ThetaModelInput& m, const std::vector<double>& basis) {
  const Eigen::MatrixXd b = ThetaBasisMatrix(basis);
  const Eigen::Matrix3d cov = b * *m.covariance_rad2 * b.transpose();
  return cov.diagonal().cwiseMax(0.0).cwiseSqrt();
}

}  // namespace

std::string AppliedThetaModelSection(
    const ImageSet& set, const std::vector<CameraCalibrationInput>& calibration,
    const std::string& theta_model_path) {
  std::ostringstream md;
  for (size_t c = 0; c < calibration.size(); ++c) {
    const std::optional<ThetaModelInput>& m = calibration[c].theta_model;
    if (!m) continue;
    if (md.tellp() == 0)
      md << "## Boresight over time (`" << theta_model_path << "`)\n\n"
         << "Each image's theta is the calibrated model at its exposure, theta0 + rate "
            "(t - t0) + the orbital terms at its argument of latitude; "
         << (m->covariance_rad2 ? "its covariance, [theta0; terms] in full, is carried "
                                  "into every point's problem."
                                : "without theta_model_covariance.csv its uncertainty is "
                                  "not carried.")
         << "\n\n| camera | model | t0 | data over | images | t1 range | t2 range | t3 "
            "range | largest sd t1 / t2 / t3 |\n|---|---|---|---|---|---|---|---|---|\n";
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
    Eigen::Vector3d sd_max = Eigen::Vector3d::Zero();
    int n = 0;
    for (size_t i = 0; i < set.images.size(); ++i) {
      if (set.images[i].camera != static_cast<int>(c)) continue;
      ++n;
      lo = lo.cwiseMin(m->image_theta_rad[i]);
      hi = hi.cwiseMax(m->image_theta_rad[i]);
      if (m->covariance_rad2) sd_max = sd_max.cwiseMax(SdAt(*m, m->image_basis[i]));
    }
    md << "| " << set.cameras[c].id << " | " << ThetaModelName(m->model) << " | "
       << FormatIsoUtc(m->t0, 3) << " | " << FormatWith("%.2f", m->span_days)
       << " days | " << n;
    for (int a = 0; a < 3; ++a)
      md << " | " << FormatWith("%+.3f", lo[a] * kRadToArcsec) << " to "
         << FormatWith("%+.3f", hi[a] * kRadToArcsec) << "\"";
    md << " | ";
    if (m->covariance_rad2)
      md << FormatWith("%.3f", sd_max[0] * kRadToArcsec) << " / "
         << FormatWith("%.3f", sd_max[1] * kRadToArcsec) << " / "
         << FormatWith("%.3f", sd_max[2] * kRadToArcsec) << "\"";
    else
      md << "not known";
    md << " |\n";
  }
  if (md.tellp() > 0) md << "\n";
  return md.str();
}

}  // namespace boresight::io
